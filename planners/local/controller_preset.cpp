#include "terranav/planners/local/controller_preset.hpp"

#include <sstream>

#include "terranav/core/param_table.hpp"

namespace terranav {

namespace {

const ParamTable<TerrainAnalysisParams>& analysisTable() {
  static const ParamTable<TerrainAnalysisParams> table =
      ParamTable<TerrainAnalysisParams>()
          .number("sock_delta_m", &TerrainAnalysisParams::sock_delta_m, ParamRange::kPositive)
          .number("sock_lambda", &TerrainAnalysisParams::sock_lambda, ParamRange::kPositive)
          .number("sock_alpha", &TerrainAnalysisParams::sock_alpha, ParamRange::kNonNegative)
          .flag("unknown_is_traversable", &TerrainAnalysisParams::unknown_is_traversable);
  return table;
}

}  // namespace

ControllerPreset loadControllerPreset(const std::string& path) {
  return readControllerPreset(ConfigNode::loadFile(path), path);
}

ControllerPreset readControllerPreset(const ConfigNode& root, const std::string& path) {
  root.allowOnly({"name", "description", "mppi", "costs", "terrain", "robot", "robot_overrides"});
  ControllerPreset preset;
  preset.source_file = path;
  root.read("name", preset.name);
  root.read("description", preset.description);
  if (root.has("mppi")) preset.mppi = readMppiParams(root.child("mppi"));
  if (root.has("costs")) preset.costs = readCostParams(root.child("costs"));
  if (root.has("terrain")) {
    analysisTable().readStrict(root.child("terrain"), preset.terrain);
    preset.terrain.validate(path.c_str());
  }
  if (root.has("robot")) preset.robot_expected = readRobotValues(root.child("robot"));
  if (root.has("robot_overrides"))
    preset.robot_overrides = readRobotValues(root.child("robot_overrides"));
  if (preset.name.empty()) preset.name = path;
  return preset;
}

ControllerSetup resolveController(const ControllerPreset& preset, const RobotParams& robot) {
  const std::string source = preset.source_file.empty() ? preset.name : preset.source_file;
  requireRobotValues(robot, preset.robot_expected, source);
  ControllerSetup s;
  s.name = preset.name;
  s.terrain.robot =
      applyRobotOverrides(robot, preset.robot_overrides, source, &s.terrain.overrides);
  s.terrain.analysis = preset.terrain;
  s.terrain.costs = preset.costs;
  s.terrain = s.terrain.resolved();
  s.mppi = preset.mppi;
  s.mppi.limits = s.terrain.robot.driveLimits();
  s.mppi.validate(source);
  return s;
}

std::string toYaml(const ControllerPreset& preset, const ControllerSetup& setup) {
  std::ostringstream o;
  o << "name: " << preset.name << "\nmppi:\n";
  writeMppiParams(setup.mppi, o, "  ");
  o << "costs:\n";
  writeCostParams(setup.terrain.costs, o, "    ");
  o << "terrain:\n";
  analysisTable().write(setup.terrain.analysis, o, "  ");
  o << "# robot " << setup.terrain.robot.name << " (" << setup.terrain.robot.origin()
    << "), overrides: " << describeOverrides(setup.terrain.overrides) << "\nrobot:\n";
  for (const std::string& key : robotParamKeys())
    o << "  " << key << ": " << robotValue(setup.terrain.robot, key, "robot") << "\n";
  return o.str();
}

}  // namespace terranav
