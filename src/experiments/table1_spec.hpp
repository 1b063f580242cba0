#pragma once
// Table 1's fixed content: its maps, methods and the paper's published figures, and the
// contexts (loaded map, map x method) its tasks share during a run. Private to the layer.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/planners/global/terrain_planning.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/planners/local/mppi.hpp"
#include "terranav/viz/figure.hpp"

namespace terranav::table1 {

/// A map of the table: where it comes from and the paper column it reproduces.
struct MapSpec {
  const char* id;
  const char* label;
  int authors_index;     ///< 1..3 for the authors' maps, 0 for procedural ones
  const char* scenario;  ///< scenario file under scenarios/ (map, tasks and robot)
};

/// A method: controller preset, the authors' results-file tag and the figure colour.
struct MethodSpec {
  const char* id;
  const char* preset;
  const char* authors_tag;  ///< "sr" / "trav" for the authors' methods, "" for ours
  viz::Rgba colour;
};

/// Every map of the table, in table order.
const std::vector<MapSpec>& mapSpecs();
/// Every method of the table, in table order.
const std::vector<MethodSpec>& methodSpecs();
/// The map with this id; InputError naming --maps and the valid ids otherwise.
const MapSpec& findMap(const std::string& id);
/// The method with this id; InputError naming --methods and the valid ids otherwise.
const MethodSpec& findMethod(const std::string& id);

/// The paper's Table 1 (tasks solved by both methods): success %, path length m, sim time s.
struct PaperCell {
  double success_pct, length_m, time_s;
};
/// The paper's cell for an authors' map (1..3) and method SR or ST; nullopt otherwise.
std::optional<PaperCell> paperTable1(int authors_index, const std::string& method);

/// A loaded map with everything its tasks share (immutable during the run).
struct MapContext {
  const MapSpec* spec = nullptr;
  ElevationMap map;
  std::vector<SolidBox> solids;  ///< the scenario's static boxes (Bullet plant)
  std::vector<NavTask> tasks;
  std::vector<std::string> input_files;  ///< scenario, robot and data files the map came from
  RobotParams robot;                     ///< the scenario's robot
  std::unique_ptr<TerrainModel> safety;  ///< the robot with the paper's analysis and limits
};

/// A (map, method) pair: the preset applied to the map's robot, its terrain and cost model.
struct PairContext {
  const MapContext* map = nullptr;
  const MethodSpec* method = nullptr;
  std::string preset_file;
  ControllerPreset preset;
  ControllerSetup setup;
  std::unique_ptr<TerrainModel> terrain;
  std::unique_ptr<TrajectoryCost> cost;
  std::unique_ptr<TerrainPlanningContext> planning;  ///< for the global reference only
};

}  // namespace terranav::table1
