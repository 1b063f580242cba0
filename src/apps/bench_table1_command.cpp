// terranav bench table1: the paper's Table 1 experiment (MPPI with the Slope-Roughness and
// Slope-Traversability cost functions on the authors' maps and their procedural versions).

#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/table1.hpp"

namespace terranav::apps {

void addBenchTable1Command(CLI::App& app, const std::vector<std::string>& command_line) {
  struct State {
    Table1Options options;
    bool no_resume = false;
    bool no_figures = false;
    std::string plant = "kinematic";
  };
  auto state = std::make_shared<State>();
  Table1Options& o = state->options;
  o.source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "table1", "Reproduce the paper's Table 1: MPPI SR/ST on the authors' and procedural maps");
  addAuthorsDataOption(*cmd, o.authors_data_dir);
  cmd->add_option("--maps", o.maps,
                  "Map ids, comma separated: " + io::joined(table1MapIds(), ",") +
                      " (default: all available)")
      ->delimiter(',');
  cmd->add_option(
         "--methods", o.methods,
         "Method ids, comma separated: " + io::joined(table1MethodIds(), ",") + " (default: all)")
      ->delimiter(',');
  addIntegerOption(*cmd, "bench table1", "--tasks", o.tasks, 0, sizeBudget().tasks,
                   "Run only the first N tasks of each map (0: all)");
  addIntegerOption(*cmd, "bench table1", "--threads", o.threads, 0, 1024,
                   "Worker threads (0: all cores)");
  addIntegerOption(*cmd, "bench table1", "--seed", o.seed, 0, kMaxSeed,
                   "Base seed (per task: deriveSeed)");
  cmd->add_option("--reference", o.reference,
                  "line (the authors' straight line to the goal) or global (a Theta* path on the "
                  "map with the method's costs)")
      ->capture_default_str();
  cmd->add_option("--output", o.output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--source-dir", o.source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->add_flag("--no-resume", state->no_resume, "Recompute tasks already in <output>/.runs");
  cmd->add_flag("--no-figures", state->no_figures, "Do not write the PNG figures");
  cmd->add_option("--plant", state->plant, "kinematic (the authors' protocol) or bullet")
      ->capture_default_str();
  cmd->add_flag("--replay-bullet", state->options.replay_bullet,
                "Kinematic plant: replay each success's executed trajectory on the Bullet robot "
                "(checkTrajectory) and report it physically safe or not");
  cmd->callback([state, command_line] {
    Table1Options options = state->options;
    options.resume = !state->no_resume;
    options.figures = !state->no_figures;
    options.plant = parsePlantKind(state->plant, "bench table1", "--plant");
    options.run_info = commandRunInfo(command_line);
    std::cout << runTable1(options, std::cerr).markdown;
  });
}

}  // namespace terranav::apps
