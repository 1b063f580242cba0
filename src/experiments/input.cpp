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

NavTask checkedTask(const std::string& input, const Scenario& scenario,
                    const PoseValidity& validity, double goal_tolerance_m, bool line_given,
                    int task_id, Pose2 start, bool start_yaw_given, const Pose2& goal) {
  NavTask task{-1, start, goal};
  if (line_given) {
    for (const auto& [pose, option] : {std::pair{start, "--start"}, std::pair{goal, "--goal"}})
      TERRANAV_REQUIRE(std::isfinite(pose.yaw) && scenario.map.geometry().cellAt(pose.position()),
                       input, option, "is off the map", toText(pose.x) + "," + toText(pose.y));
    if (!start_yaw_given) task.start.yaw = std::atan2(goal.y - start.y, goal.x - start.x);
  } else {
    task = findTask(scenario, input, task_id);  // the loader keeps its poses on the map
  }
  const char* start_option = line_given ? "--start" : "--task";
  const char* goal_option = line_given ? "--goal" : "--task";
  const PoseFault at_start = validity.check(task.start);
  TERRANAV_REQUIRE(at_start == PoseFault::kNone, input, start_option,
                   std::string("the start is not a valid pose for the robot on the map (") +
                       toString(at_start) + ")",
                   toText(task.start.x) + "," + toText(task.start.y));
  // Reached within the tolerance, at whatever heading: rings around the goal, 16 headings.
  bool goal_valid = false;
  const int rings = static_cast<int>(std::floor(goal_tolerance_m / 0.05 + 1e-9));
  for (int ring = 0; ring <= rings && !goal_valid; ++ring)
    for (int k = 0; k < (ring == 0 ? 1 : 8) && !goal_valid; ++k)
      for (int h = 0; h < 16 && !goal_valid; ++h) {
        const double r = 0.05 * ring, a = k * M_PI / 4;
        goal_valid = validity.check({task.goal.x + r * std::cos(a), task.goal.y + r * std::sin(a),
                                     h * M_PI / 8}) == PoseFault::kNone;
      }
  TERRANAV_REQUIRE(goal_valid, input, goal_option,
                   "no pose within " + toText(goal_tolerance_m) +
                       " m of the goal is valid for the robot at any heading (" +
                       toString(validity.check(task.goal)) + " at the goal)",
                   toText(task.goal.x) + "," + toText(task.goal.y));
  return task;
}

std::string displayName(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  return std::filesystem::path(path).filename().string();
}

}  // namespace terranav
