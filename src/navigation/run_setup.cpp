#include "terranav/navigation/run_setup.hpp"

#include <filesystem>

#include "terranav/core/error.hpp"
#include "terranav/planners/local/controller_preset.hpp"

namespace terranav {

std::string controllerPresetPath(const std::string& name_or_file, const std::string& source_dir,
                                 const std::string& source, const std::string& key) {
  if (std::filesystem::is_regular_file(name_or_file)) return name_or_file;
  const std::string dir = source_dir + "/scenarios/controllers";
  const std::string named = dir + "/" + name_or_file + ".yaml";
  TERRANAV_REQUIRE(std::filesystem::is_regular_file(named), source, key,
                   "neither a file nor a preset in " + dir, name_or_file);
  return named;
}

TerrainSetup scenarioTerrainSetup(const Scenario& scenario, const std::string& preset_file) {
  if (preset_file.empty()) {
    TerrainSetup s;
    s.robot = scenario.robot;
    return s.resolved();
  }
  return resolveController(loadControllerPreset(preset_file), scenario.robot).terrain;
}

NavigationWorld scenarioNavigationWorld(const Scenario& scenario, const ControllerSetup& setup,
                                        PlantKind plant) {
  NavigationWorld world;
  world.truth = &scenario.map;
  world.solids = &scenario.solids;
  world.robot = &setup.terrain.robot;
  world.plant = plant;
  world.planning = setup.terrain;
  return world;
}

}  // namespace terranav
