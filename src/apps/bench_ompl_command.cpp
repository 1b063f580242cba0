// terranav bench ompl: the OMPL benchmark of every registered planner (experiments layer,
// ompl_benchmark.hpp); this file parses its options.

#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/experiments/ompl_benchmark.hpp"

namespace terranav::apps {

void addBenchOmplCommand(CLI::App& app, const std::vector<std::string>& command_line) {
  struct State {
    OmplBenchmarkOptions options;
    bool no_resume = false;
  };
  auto state = std::make_shared<State>();
  OmplBenchmarkOptions& o = state->options;
  o.source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "ompl", "OMPL benchmark of every registered planner (grid planners included) on terrain");
  cmd->add_option("--scenarios", o.scenarios,
                  "Scenario or map files (default: authors_map_1..3 and sim_world)");
  addAuthorsDataOption(*cmd, o.authors_data);
  cmd->add_option("--planners", o.planners,
                  "Planner names, separated by spaces or commas (default: all registered)")
      ->delimiter(',');
  addIntegerOption(*cmd, "bench ompl", "--queries", o.queries, 1, sizeBudget().tasks,
                   "Task pairs per map, spread over the task list");
  addIntegerOption(*cmd, "bench ompl", "--runs", o.runs, 1, 100000,
                   "Runs per sampling planner and query");
  cmd->add_option("--time-limit", o.time_limit_s, "Time limit per run, s")->capture_default_str();
  cmd->add_option("--objective", o.objective, "terrain or length")->capture_default_str();
  addIntegerOption(*cmd, "bench ompl", "--seed", o.seed, 0, kMaxSeed,
                   "OMPL seed, set once per run");
  cmd->add_option("--output-dir", o.output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--costs", o.costs,
                  "Controller preset (file or name) whose costs, Sock parameters and robot "
                  "overrides the planners use (default: the built-in costs)");
  cmd->add_flag("--no-resume", state->no_resume,
                "Rerun experiments already finished in <output>/.runs");
  cmd->add_option("--source-dir", o.source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([state, command_line] {
    OmplBenchmarkOptions options = state->options;
    options.resume = !state->no_resume;
    options.run_info = commandRunInfo(command_line);
    runOmplBenchmarkSuite(options, std::cout);
  });
}

}  // namespace terranav::apps
