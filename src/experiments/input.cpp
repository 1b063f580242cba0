#include "terranav/experiments/input.hpp"

#include <filesystem>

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

std::string displayName(const Scenario& scenario, const std::string& path) {
  if (!scenario.name.empty()) return scenario.name;
  return std::filesystem::path(path).filename().string();
}

}  // namespace terranav
