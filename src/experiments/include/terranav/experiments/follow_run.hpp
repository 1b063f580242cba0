#pragma once
// One task of a scenario, or a start and goal on any map, with an MPPI controller preset
// (`terranav follow`), printed and rendered as a figure.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"

namespace terranav {

/// Which task (or start and goal) to follow with which preset, and where to write the results.
struct FollowRunOptions {
  std::string input;
  std::string authors_data;
  std::string controller;
  std::string source_dir;  ///< repository root holding scenarios/controllers/
  std::string output;
  std::string csv;
  std::string plant = "kinematic";  ///< kinematic or bullet (parsePlantKind)
  int task_id = 0;
  bool line_given = false;       ///< follow from `start` to `goal` instead of a task (any map)
  bool start_yaw_given = false;  ///< else the start faces the goal
  Pose2 start, goal;
  std::uint64_t seed = 1;
};

/// Follows the task, prints the outcome (and each physical event) on `out` and writes the
/// figure (and CSV; with the Bullet plant also <csv stem>_3d.csv and <csv stem>_events.txt).
void runFollow(const FollowRunOptions& options, std::ostream& out);

}  // namespace terranav
