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

/// A start and goal given as --start and --goal, as a task (id -1): the start faces the goal
/// unless its yaw is given. InputError naming the input and the option when either is off the
/// map.
NavTask givenTask(const std::string& input, const Scenario& scenario, Pose2 start,
                  bool start_yaw_given, const Pose2& goal);

/// InputError naming the input and `start_option` or `goal_option` unless the task's start is a
/// valid pose for the robot (not on an obstacle or unknown cells, not too steep) and some pose
/// within `goal_tolerance_m` of its goal is valid at some heading.
void requireUsableTask(const std::string& input, const PoseValidity& validity, const NavTask& task,
                       double goal_tolerance_m, const char* start_option, const char* goal_option);

/// A display name for a loaded input: the scenario name, else the file name without folder.
std::string displayName(const Scenario& scenario, const std::string& path);

}  // namespace terranav
