// terranav plan: one global planning query with any registered planner (experiments layer,
// planning_run.hpp); this file parses its options.

#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/planning_run.hpp"
#include "terranav/planners/global/ompl/ompl_tools.hpp"

namespace terranav::apps {

void addPlanCommand(CLI::App& app) {
  struct State {
    PlanningRunOptions options;
    std::string start, goal;
  };
  auto state = std::make_shared<State>();
  PlanningRunOptions& o = state->options;
  CLI::App* cmd = app.add_subcommand(
      "plan", "Plan one global path (grid A*/Theta* or an OMPL planner) and render it");
  addInputArgument(*cmd, o.input);
  addAuthorsDataOption(*cmd, o.authors_data);
  cmd->add_option("--planner", o.planner, "One of: " + io::joined(registeredPlannerNames()))
      ->capture_default_str();
  cmd->add_option("--start", state->start, "Start x,y[,yaw] in metres / radians");
  cmd->add_option("--goal", state->goal, "Goal x,y[,yaw]");
  addIntegerOption(*cmd, "plan", "--task", o.task_id, 0, std::numeric_limits<int>::max(),
                   "Use this task of the scenario instead of --start/--goal");
  cmd->add_option("--time-limit", o.time_limit_s, "Planner time limit, s")->capture_default_str();
  cmd->add_option("--objective", o.objective, "terrain or length")->capture_default_str();
  cmd->add_option("--planner-params", o.params_file,
                  "YAML file {planner: {parameter: value}} of OMPL planner parameters");
  addIntegerOption(*cmd, "plan", "--seed", o.seed, 0, kMaxSeed, "OMPL seed (set once per process)");
  o.source_dir = sourceDirDefault();
  cmd->add_option("--costs", o.costs,
                  "Controller preset (file or name) whose costs, Sock parameters and robot "
                  "overrides the planner uses (default: the built-in costs)");
  cmd->add_option("--source-dir", o.source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->add_option("--output,-o", o.csv, "Write the path as CSV (x,y,yaw)");
  cmd->add_option("--png", o.png, "Render the path on the map into this PNG");
  cmd->callback([state] {
    PlanningRunOptions options = state->options;
    options.line_given = !state->start.empty() || !state->goal.empty();
    if (options.line_given && options.task_id < 0) {
      TERRANAV_REQUIRE(!state->start.empty() && !state->goal.empty(), "plan", "--start/--goal",
                       "both are required unless --task is given",
                       state->start + " " + state->goal);
      options.start = parsePose(state->start, "plan", "--start", options.start_yaw_given);
      options.goal = parsePose(state->goal, "plan", "--goal", options.goal_yaw_given);
    }
    runPlanning(options, std::cout);
  });
}

}  // namespace terranav::apps
