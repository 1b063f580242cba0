#pragma once
// `terranav navigate`: one task, the whole route of a scenario, or a start and goal on any map, in
// the closed loop (mapping and planning about 1 Hz, the local controller at 10 Hz, on the map
// being built; navigation_loop.hpp), printed with progress and written as files: the trajectory
// CSV (and, on the Bullet plant, the 3D trajectory and the events), the updates' log, the final
// live map, a figure of the trajectory over the final map with the route dashed, and optionally
// one frame per update.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/navigation/navigation_loop.hpp"

namespace terranav {

/// What to run and where to write it.
struct NavigationRunOptions {
  std::string input;
  std::string authors_data;
  std::string source_dir;      ///< repository root holding scenarios/controllers/
  std::string local = "mppi";  ///< mppi or dwa
  /// Preset name or file: MPPI's settings and costs, or for DWA the cost terms that binarise the
  /// map. Empty: the scenario's, else terranav_sr (MPPI) or authors_st (DWA).
  std::string controller;
  std::string planner = "thetastar";  ///< route, or a planner name (plannerNames())
  std::string plant = "kinematic";
  std::string odometry = "exact";  ///< exact or drifting
  int task_id = -1;                ///< >= 0: this task
  bool route = false;              ///< the scenario's route, waypoint after waypoint
  bool line_given = false;         ///< drive from `start` to `goal` (any map, tasks or not)
  bool start_yaw_given = false;    ///< else the start faces the goal
  Pose2 start, goal;
  std::uint64_t seed = 1;
  double time_limit_s = 0.0;     ///< 0: automatic
  double command_delay_s = 0.0;  ///< NavigationOptions::command_delay_s
  /// The planner's extra cost per metre through unseen cells (NavigationOptions)
  double unseen_cost_per_m = NavigationOptions{}.unseen_cost_per_m;
  std::string output;      ///< figure; empty: navigate_<name>_<task N|route>.png
  std::string csv;         ///< trajectory CSV (x,y,yaw); siblings <stem>_updates.csv, ...
  std::string map_output;  ///< final live map (.asc, .xml, .png, .tif); empty: none
  std::string frames_dir;  ///< one PNG per update; empty: none
};

/// Runs it, prints one progress line per update and the outcome on `out`, writes the files.
/// Throws InputError naming the option for a bad one: not exactly one of task, route and
/// start/goal, or a start or goal the robot cannot use (requireUsableTask).
void runNavigation(const NavigationRunOptions& options, std::ostream& out);

}  // namespace terranav
