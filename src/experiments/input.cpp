#include "terranav/experiments/input.hpp"

#include <cmath>
#include <filesystem>
#include <utility>

#include "terranav/core/error.hpp"

namespace terranav {

Scenario loadInput(const std::string& path, const std::string& authors_data_dir,
                   const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  TERRANAV_REQUIRE(fs::exists(path, ec), path, option, "file not found", path);
  TERRANAV_REQUIRE(!fs::is_directory(path, ec), path, option,
                   "is a folder; expected a scenario or map file", path);
  ScenarioContext context;
  context.authors_data_dir = authors_data_dir;
  return loadMapOrScenario(path, context);
}

const NavTask& findTask(const Scenario& scenario, const std::string& input, int task_id) {
  for (const NavTask& t : scenario.tasks)
    if (t.id == task_id) return t;
  throwInputError(input, "--task",
                  scenario.tasks.empty()
                      ? std::string("the input has no tasks")
                      : "no task with this id (ids " + toText(scenario.tasks.front().id) + " .. " +
                            toText(scenario.tasks.back().id) + ")",
                  toText(task_id));
}

NavTask givenTask(const std::string& input, const Scenario& scenario, const PoseValidity& validity,
                  Pose2 start, bool start_yaw_given, const Pose2& goal) {
  for (const auto& [pose, option] : {std::pair{start, "--start"}, std::pair{goal, "--goal"}})
    TERRANAV_REQUIRE(std::isfinite(pose.yaw) && scenario.map.geometry().cellAt(pose.position()),
                     input, option, "is off the map", toText(pose.x) + "," + toText(pose.y));
  if (!start_yaw_given) start.yaw = std::atan2(goal.y - start.y, goal.x - start.x);
  const PoseFault at_start = validity.check(start);
  TERRANAV_REQUIRE(
      at_start == PoseFault::kNone, input, "--start",
      std::string("is not a valid pose for the robot on the map (") + toString(at_start) + ")",
      toText(start.x) + "," + toText(start.y));
  bool goal_valid = false;
  for (int k = 0; k < 16 && !goal_valid; ++k)
    goal_valid = validity.check({goal.x, goal.y, goal.yaw + k * M_PI / 8}) == PoseFault::kNone;
  TERRANAV_REQUIRE(goal_valid, input, "--goal",
                   std::string("is not a valid pose for the robot on the map at any heading (") +
                       toString(validity.check(goal)) + ")",
                   toText(goal.x) + "," + toText(goal.y));
  return {-1, start, goal};
}

std::string displayName(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  return std::filesystem::path(path).filename().string();
}

}  // namespace terranav
