#pragma once
// How a command or experiment turns a scenario and an optional controller preset into the one
// terrain setup (robot, analysis, validity, costs) every part of a run uses.

#include <string>

#include "terranav/costs/terrain_model.hpp"
#include "terranav/navigation/navigation_loop.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/planners/local/controller_preset.hpp"

namespace terranav {

/// A controller preset file: `name_or_file` when that file exists, else
/// <source_dir>/scenarios/controllers/<name>.yaml. Throws InputError naming `source` and `key`.
std::string controllerPresetPath(const std::string& name_or_file, const std::string& source_dir,
                                 const std::string& source, const std::string& key);

/// The scenario robot's terrain setup; with a preset file, that preset's costs, Sock parameters
/// and robot sections applied (resolveController), as follow uses them.
TerrainSetup scenarioTerrainSetup(const Scenario& scenario, const std::string& preset_file);

/// The closed loop's world on a scenario: its map and solids as the ground truth, the preset's
/// robot (overrides applied) on `plant`, and the preset's terrain setup for the planner. Refers
/// to `scenario` and `setup`, which must outlive it.
NavigationWorld scenarioNavigationWorld(const Scenario& scenario, const ControllerSetup& setup,
                                        PlantKind plant);

}  // namespace terranav
