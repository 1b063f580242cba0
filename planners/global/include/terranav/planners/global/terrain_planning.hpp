#pragma once
// Everything a global planner needs on one map, built once: the terrain analysis layers, the
// validity predicate, the cost model from costs/, and two cost grids over the same per-metre
// cost field (1 + the model's per-state terrain cost):
//  - searchGrid: free = valid at every heading (grid A*/Theta*, whose robot turns in place);
//  - evalGrid:   free = the heading-independent part of validity (OMPL states add the
//                heading-dependent checks themselves).
// evaluate() is the one shared path evaluator: every planner's path is re-checked densely and
// its cost recomputed here, so all planners are compared on the same terms.

#include <memory>

#include "terranav/core/pose.hpp"
#include "terranav/costs/cost_params.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/robot/pose_validity.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

class TerrainCostModel;

/// Parameters of the planning model. The robot's footprint radius and slope/roughness limits
/// are copied into the analysis and cost parameters, so the three agree.
struct PlanningSetup {
  TerrainAnalysisParams analysis;
  RobotParams robot;
  ValidityParams validity;
  CostParams costs;
};

/// Metrics of one path, recomputed by the shared evaluator.
struct PathMetrics {
  bool valid = false;                        ///< dense re-check passed
  PoseFault first_fault = PoseFault::kNone;  ///< why not, when a sampled pose failed
  double length_m = 0.0;
  double cost = 0.0;             ///< polylineCost on evalGrid (+inf if blocked)
  double min_clearance_m = 0.0;  ///< over the dense samples
  double max_slope_rad = 0.0;    ///< over the dense samples
};

/// The planning model over one map (immutable after construction; const use is thread-safe).
class TerrainPlanningContext {
 public:
  /// Analyses the map and builds the model. Throws InputError for invalid parameters.
  TerrainPlanningContext(ElevationMap map, const PlanningSetup& setup);
  ~TerrainPlanningContext();
  TerrainPlanningContext(const TerrainPlanningContext&) = delete;
  TerrainPlanningContext& operator=(const TerrainPlanningContext&) = delete;

  const PlanningSetup& setup() const { return setup_; }
  const ElevationMap& map() const { return *map_; }
  const TerrainLayers& layers() const { return *layers_; }
  const PoseValidity& validity() const { return *validity_; }
  const TerrainCostModel& costModel() const { return *costs_; }
  const CostGrid& searchGrid() const { return search_grid_; }
  const CostGrid& evalGrid() const { return eval_grid_; }

  /// Dense re-check and metrics: every segment traced exactly on evalGrid, and poses every
  /// quarter cell (yaw interpolated along the shortest arc, as OMPL's SE2 does) checked with
  /// the validity predicate.
  PathMetrics evaluate(const Path& path) const;

 private:
  PlanningSetup setup_;
  std::unique_ptr<ElevationMap> map_;
  std::unique_ptr<TerrainLayers> layers_;
  std::unique_ptr<PoseValidity> validity_;
  std::unique_ptr<TerrainCostModel> costs_;
  CostGrid search_grid_, eval_grid_;
};

/// Poses along a polyline with each vertex's yaw pointing along its outgoing segment (the last
/// keeps the previous one, or `final_yaw` when given).
Path polylineToPath(const std::vector<Eigen::Vector2d>& points, double final_yaw = NAN);

}  // namespace terranav
