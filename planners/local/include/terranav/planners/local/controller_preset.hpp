#pragma once
// Controller presets (scenarios/controllers/*.yaml): MPPI settings, cost terms and the Sock
// parameters of the terrain analysis. A preset says nothing about the robot unless it must:
// `robot:` lists robot values it was tuned for (checked against the scenario's robot: a
// mismatch is an error naming both files), `robot_overrides:` replaces robot values on purpose
// (printed in the run's provenance). resolveController joins a preset with a robot.

#include <string>

#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/cost_params.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/planners/local/mppi.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

/// A controller preset file as read.
struct ControllerPreset {
  std::string name;
  std::string description;
  std::string source_file;
  MppiParams mppi;                ///< limits are the robot's, set by resolveController
  CostParams costs;               ///< robot values are the robot's, set by the terrain setup
  TerrainAnalysisParams terrain;  ///< Sock parameters; the footprint radius is the robot's
  RobotValues robot_expected;     ///< `robot:` values the preset was tuned for
  RobotValues robot_overrides;    ///< `robot_overrides:` values that replace the robot's
};

/// Loads a preset; keys name, description, mppi, costs, terrain, robot, robot_overrides.
/// Throws InputError naming the file and key.
ControllerPreset loadControllerPreset(const std::string& path);
/// The same from parsed YAML (e.g. a preset with a study's overrides applied); `path` becomes
/// the preset's source_file.
ControllerPreset readControllerPreset(const ConfigNode& root, const std::string& path);

/// A preset applied to a robot: the terrain setup (robot with overrides, analysis, costs) and
/// the MPPI parameters with the robot's limits.
struct ControllerSetup {
  std::string name;
  TerrainSetup terrain;
  MppiParams mppi;
};

/// Checks the preset's `robot:` values against `robot` and applies its overrides. Throws
/// InputError naming both files on a mismatch.
ControllerSetup resolveController(const ControllerPreset& preset, const RobotParams& robot);

/// The resolved configuration as YAML in the preset layout, with the robot values used (a
/// `robot:` section, so the file reads back as a preset tuned for that robot).
std::string toYaml(const ControllerPreset& preset, const ControllerSetup& setup);

}  // namespace terranav
