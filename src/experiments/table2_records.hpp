#pragma once
// One closed-loop run of the Table 2 experiment as stored, reported and plotted.

#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/experiments/table2.hpp"
#include "terranav/navigation/scenario.hpp"

namespace terranav::table2 {

/// The features of sim_world the paper's outcomes name (scenarios/sim_world.yaml): the pit, the
/// ledge, the steep ramp, and the bricks (its solids standing on the ground below 0.3 m).
struct WorldFeatures {
  Box2 pit, ledge, steep_ramp;
  std::vector<Box2> bricks;
  double robot_half_diagonal_m = 0.0;  ///< the chassis' reach from its centre
};

/// The features of a loaded sim_world.
WorldFeatures sim_worldFeatures(const Scenario& scenario);

/// What one run did.
struct RunRecord {
  std::string method;     ///< table2MethodIds()
  std::string reference;  ///< route or global
  int seed_index = 0;
  std::string status;  ///< toString(NavigationStatus)
  int waypoints_reached = 0;
  int waypoints = 0;
  double path_length_m = 0.0;
  double travel_time_s = 0.0;
  double step_time_ms = 0.0;  ///< mean wall time of a control computation
  double wall_time_s = 0.0;
  bool tipped = false;
  bool touched_brick = false;  ///< the chassis reached into a brick's footprint
  bool entered_pit = false;    ///< the robot's centre over the pit
  bool crossed_ledge = false;  ///< the centre passed over the ledge
  bool entered_steep_ramp = false;
  double end_to_brick_m = 0.0;  ///< from the final pose to the nearest brick
  Path trajectory;

  bool completed() const { return waypoints_reached == waypoints && waypoints > 0; }
  /// The stored text (one key=value line each, then the trajectory) and its reader.
  std::string serialise() const;
  static bool parse(const std::string& text, RunRecord& out);
};

/// The events of a trajectory against the features.
void detectEvents(const WorldFeatures& features, RunRecord& r);

/// The verdict on a paper's outcome that holds in `holds` of `runs` runs: reproduced (every run),
/// reproduced in most runs (the 95 % Wilson interval of the share above one half), partly, or
/// not reproduced (none).
std::string outcomeVerdict(int holds, int runs);

/// Display name of a method: "MPPI-SR", "MPPI-ST" or "DWA".
std::string methodName(const std::string& method);
/// Display name of a method and reference, e.g. "MPPI-SR, route line".
std::string label(const std::string& method, const std::string& reference);

/// table2.md, runs.csv, table2.png and README.md from the runs; returns the Markdown text.
std::string writeReport(const Table2Options& options, const Scenario& scenario,
                        const std::vector<RunRecord>& runs, int resumed);

}  // namespace terranav::table2
