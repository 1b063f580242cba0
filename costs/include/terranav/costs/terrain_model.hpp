#pragma once
// One terrain model value: the map, its analysis layers, the pose-validity predicate and the
// cost model, built from one setup struct. Every command, planner and experiment builds its
// model here, so the robot's footprint radius and limits reach the analysis, the validity
// predicate and the cost terms from one place (RobotParams).

#include <memory>
#include <string>
#include <vector>

#include "terranav/costs/cost_params.hpp"
#include "terranav/robot/pose_validity.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

class TerrainCostModel;

/// Everything that defines a terrain model. The robot's values win: resolved() copies its
/// footprint radius into the analysis and its radius, slope/roughness limits and support
/// geometry into the costs, so the parts cannot disagree.
struct TerrainSetup {
  RobotParams robot;                     ///< after any preset overrides
  std::vector<RobotOverride> overrides;  ///< robot values a preset replaced (provenance)
  TerrainAnalysisParams analysis;
  ValidityParams validity;
  CostParams costs;

  /// The setup with the robot's values copied into analysis and costs and the optional analysis
  /// layers the active cost terms read requested, validated.
  TerrainSetup resolved() const;
  /// One line for provenance: robot, its file and the overrides.
  std::string describeRobot() const;
};

/// The immutable model over one map (const use is thread-safe).
class TerrainModel {
 public:
  /// Analyses the map and builds validity and costs. Throws InputError for invalid parameters.
  TerrainModel(ElevationMap map, const TerrainSetup& setup);
  ~TerrainModel();
  TerrainModel(const TerrainModel&) = delete;
  TerrainModel& operator=(const TerrainModel&) = delete;

  const TerrainSetup& setup() const { return setup_; }
  const RobotParams& robot() const { return setup_.robot; }
  const ElevationMap& map() const { return *map_; }
  const TerrainLayers& layers() const { return *layers_; }
  const PoseValidity& validity() const { return *validity_; }
  const TerrainCostModel& costModel() const { return *costs_; }

 private:
  TerrainSetup setup_;
  std::unique_ptr<ElevationMap> map_;
  std::unique_ptr<TerrainLayers> layers_;
  std::unique_ptr<PoseValidity> validity_;
  std::unique_ptr<TerrainCostModel> costs_;
};

}  // namespace terranav
