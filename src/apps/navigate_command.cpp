// terranav navigate: a task or the route of a scenario in the closed loop (mapping, planning and
// MPPI on the map being built), with progress, figure and files.

#include <iostream>
#include <limits>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/navigation_run.hpp"

namespace terranav::apps {

void addNavigateCommand(CLI::App& app) {
  struct State {
    NavigationRunOptions options;
    std::string start, goal;
  };
  auto state = std::make_shared<State>();
  NavigationRunOptions* o = &state->options;
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = app.add_subcommand(
      "navigate",
      "Run a task, the route or a start and goal in the closed loop: mapping and global "
      "planning about 1 Hz, MPPI at 10 Hz on the map being built");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  addIntegerOption(*cmd, "navigate", "--task", o->task_id, 0, std::numeric_limits<int>::max(),
                   "Task id");
  cmd->add_flag("--route", o->route, "Drive the scenario's route, waypoint after waypoint");
  cmd->add_option("--start", state->start,
                  "Start x,y[,yaw] in metres / radians (with --goal; any map; default yaw: facing "
                  "the goal)");
  cmd->add_option("--goal", state->goal, "Goal x,y[,yaw] (with --start; reached within 0.15 m)");
  cmd->add_option("--local", o->local,
                  "Local controller: mppi, or dwa (the dynamic window approach on the map "
                  "binarised by the preset's cost terms, unknown cells blocked, 0.25 m inflation)")
      ->capture_default_str();
  cmd->add_option("--controller", o->controller,
                  "Preset file or name in scenarios/controllers: MPPI's settings and costs, or the "
                  "costs that binarise DWA's map (default: the scenario's, else terranav_sr; "
                  "authors_st for DWA)");
  cmd->add_option("--planner", o->planner,
                  "Global planner on the live map (a name of `terranav plan --help`), or route: "
                  "the straight line to the next waypoint")
      ->capture_default_str();
  cmd->add_option("--plant", o->plant, "kinematic or bullet")->capture_default_str();
  cmd->add_option("--odometry", o->odometry, "exact or drifting (the simulated odometry's errors)")
      ->capture_default_str();
  addIntegerOption(*cmd, "navigate", "--seed", o->seed, 0, kMaxSeed,
                   "Seed of camera noise, odometry and MPPI");
  cmd->add_option("--time-limit", o->time_limit_s,
                  "Simulated seconds before a timeout (0: five times the route at the robot's top "
                  "speed, plus 60 s)")
      ->capture_default_str();
  cmd->add_option("--command-delay", o->command_delay_s,
                  "Seconds each command takes to reach the robot, the previous one in force "
                  "until then (a controller whose step takes this long), in [0, 0.1)")
      ->capture_default_str();
  cmd->add_option("--unseen-cost", o->unseen_cost_per_m,
                  "The global planner's extra cost per metre through cells the live map does not "
                  "know yet (flat known ground costs 1 per metre; 0: unseen ground as if flat)")
      ->capture_default_str();
  cmd->add_option("--output,-o", o->output,
                  "PNG figure (default: navigate_<name>_<task_N|route>.png)");
  cmd->add_option("--csv", o->csv,
                  "Trajectory CSV (x,y,yaw); also <stem>_updates.csv, and with --plant bullet "
                  "<stem>_3d.csv and <stem>_events.txt");
  cmd->add_option("--map-out", o->map_output,
                  "Write the final live map (.asc, .xml, .png or .tif)");
  cmd->add_option("--frames", o->frames_dir, "Write one PNG per mapping update into this folder");
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([state] {
    NavigationRunOptions options = state->options;
    options.line_given = parseStartAndGoal(state->start, state->goal, "navigate", options.start,
                                           options.start_yaw_given, options.goal);
    runNavigation(options, std::cout);
  });
}

}  // namespace terranav::apps
