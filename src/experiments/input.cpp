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

NavTask givenTask(const std::string& input, const Scenario& scenario, Pose2 start,
                  bool start_yaw_given, const Pose2& goal) {
  for (const auto& [pose, option] : {std::pair{start, "--start"}, std::pair{goal, "--goal"}})
    TERRANAV_REQUIRE(scenario.map.geometry().cellAt(pose.position()).has_value(), input, option,
                     "is off the map", toText(pose.x) + "," + toText(pose.y));
  if (!start_yaw_given) start.yaw = std::atan2(goal.y - start.y, goal.x - start.x);
  return {-1, start, goal};
}

namespace {

// Some pose within `radius` of `at` (rings 5 cm apart, 8 directions) valid at some of 16 headings.
bool validPoseNear(const PoseValidity& validity, const Pose2& at, double radius) {
  const int rings = static_cast<int>(std::floor(radius / 0.05 + 1e-9));
  for (int ring = 0; ring <= rings; ++ring)
    for (int k = 0; k < (ring == 0 ? 1 : 8); ++k) {
      const double r = 0.05 * ring, a = k * M_PI / 4;
      const double x = at.x + r * std::cos(a), y = at.y + r * std::sin(a);
      for (int h = 0; h < 16; ++h)
        if (validity.check({x, y, h * M_PI / 8}) == PoseFault::kNone) return true;
    }
  return false;
}

}  // namespace

void requireUsableTask(const std::string& input, const PoseValidity& validity, const NavTask& task,
                       double goal_tolerance_m, const char* start_option, const char* goal_option) {
  const PoseFault at_start = validity.check(task.start);
  TERRANAV_REQUIRE(at_start == PoseFault::kNone, input, start_option,
                   std::string("the start is not a valid pose for the robot on the map (") +
                       toString(at_start) + ")",
                   toText(task.start.x) + "," + toText(task.start.y));
  TERRANAV_REQUIRE(validPoseNear(validity, task.goal, goal_tolerance_m), input, goal_option,
                   "no pose within " + toText(goal_tolerance_m) +
                       " m of the goal is valid for the robot at any heading (" +
                       toString(validity.check(task.goal)) + " at the goal)",
                   toText(task.goal.x) + "," + toText(task.goal.y));
}

std::string displayName(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  return std::filesystem::path(path).filename().string();
}

}  // namespace terranav
