// terranav follow: one task of a scenario with an MPPI controller preset, rendered as a figure.

#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/follow_run.hpp"

namespace terranav::apps {

void addFollowCommand(CLI::App& app) {
  struct State {
    FollowRunOptions options;
    std::string start, goal;
  };
  auto state = std::make_shared<State>();
  FollowRunOptions* o = &state->options;
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = app.add_subcommand(
      "follow",
      "Run one task (or a start and goal) with the MPPI path follower (authors' protocol) and "
      "render it");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  CLI::Option* task =
      addIntegerOption(*cmd, "follow", "--task", o->task_id, 0, std::numeric_limits<int>::max(),
                       "Task id (or --start and --goal)");
  cmd->add_option("--start", state->start,
                  "Start x,y[,yaw] in metres / radians (with --goal; any map; default yaw: facing "
                  "the goal)")
      ->excludes(task);
  cmd->add_option("--goal", state->goal, "Goal x,y[,yaw] (with --start)")->excludes(task);
  cmd->add_option("--controller", o->controller,
                  "Controller preset file or name in scenarios/controllers (default: the "
                  "scenario's, else authors_sr)");
  addIntegerOption(*cmd, "follow", "--seed", o->seed, 0, kMaxSeed, "Noise seed");
  cmd->add_option("--output,-o", o->output, "PNG file (default: follow_<name>_task_<N>.png)");
  cmd->add_option("--csv", o->csv, "Also write the trajectory as CSV (x,y,yaw)");
  cmd->add_option("--plant", o->plant,
                  "kinematic (the authors' protocol) or bullet (the four-wheel robot in Bullet)")
      ->capture_default_str();
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([state, task] {
    FollowRunOptions options = state->options;
    options.line_given = parseStartAndGoal(state->start, state->goal, "follow", options.start,
                                           options.start_yaw_given, options.goal);
    TERRANAV_REQUIRE(options.line_given || task->count() > 0, "follow", "--task/--start and --goal",
                     "give one of them", "");
    runFollow(options, std::cout);
  });
}

}  // namespace terranav::apps
