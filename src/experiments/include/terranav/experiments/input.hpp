#pragma once
// The inputs every experiment and command reads: a scenario or a bare map file.

#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/robot/pose_validity.hpp"

namespace terranav {

/// Loads a scenario or a bare map; throws InputError naming the file and the option it came
/// from when it is missing or a folder.
Scenario loadInput(const std::string& path, const std::string& authors_data_dir,
                   const std::string& option = "MAP_OR_SCENARIO");

/// The scenario's task with this id; InputError naming the input and --task otherwise.
const NavTask& findTask(const Scenario& scenario, const std::string& input, int task_id);

/// The start and goal a command drives, from --start/--goal (`line_given`; the start faces the
/// goal unless its yaw is given) or from the scenario's task --task, checked for the robot on the
/// ground truth: InputError naming the input and the option when either is off the map, the
/// start is not a valid pose (on an obstacle or unknown cells, too steep), or no pose within
/// `goal_tolerance_m` of the goal is valid at any heading.
NavTask checkedTask(const std::string& input, const Scenario& scenario,
                    const PoseValidity& validity, double goal_tolerance_m, bool line_given,
                    int task_id, Pose2 start, bool start_yaw_given, const Pose2& goal);

/// A display name for a loaded input: the scenario name, else the file name without folder.
std::string displayName(const Scenario& scenario, const std::string& path);

}  // namespace terranav
