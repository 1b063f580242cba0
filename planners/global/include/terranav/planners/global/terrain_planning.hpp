#pragma once
// Everything a global planner needs on one map, built once: the terrain model (costs/: map,
// analysis layers, validity predicate, cost model) and two cost grids over the same per-metre
// cost field (1 + the model's per-state terrain cost):
//  - searchGrid: free = valid at every heading (grid A*/Theta*, whose robot turns in place);
//  - evalGrid:   free = the heading-independent part of validity (OMPL states add the
//                heading-dependent checks themselves).
// evaluate() is the one shared path evaluator: every planner's path is re-checked densely and
// its cost recomputed here, so all planners are compared on the same terms.

#include <memory>

#include "terranav/core/pose.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"

namespace terranav {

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
  /// Builds the terrain model and the grids. Throws InputError for invalid parameters.
  TerrainPlanningContext(ElevationMap map, const TerrainSetup& setup);
  /// The same on a partially known map: `map` is a filled copy (inpaintUnknown) and `unseen`
  /// marks the cells that were unknown; each costs `unseen_cost_per_m` more per metre, so a path
  /// through unexplored ground must be that much shorter than one over known ground. Where the
  /// footprint would cover unseen cells only, the filled heights are a guess (two surfaces
  /// continued into the unknown meet in a step nothing has seen): such ground is free and flat,
  /// in the grids and for isValid().
  TerrainPlanningContext(ElevationMap map, const TerrainSetup& setup, const MaskLayer& unseen,
                         double unseen_cost_per_m);
  ~TerrainPlanningContext();
  TerrainPlanningContext(const TerrainPlanningContext&) = delete;
  TerrainPlanningContext& operator=(const TerrainPlanningContext&) = delete;

  const TerrainModel& model() const { return model_; }
  const TerrainSetup& setup() const { return model_.setup(); }
  const ElevationMap& map() const { return model_.map(); }
  const TerrainLayers& layers() const { return model_.layers(); }
  const PoseValidity& validity() const { return model_.validity(); }
  const TerrainCostModel& costModel() const { return model_.costModel(); }
  const CostGrid& searchGrid() const { return search_grid_; }
  const CostGrid& evalGrid() const { return eval_grid_; }
  /// validity().isValid(pose), except on guessed ground (see the constructor): valid there.
  bool isValid(const Pose2& pose) const;

  /// Dense re-check and metrics: every segment traced exactly on evalGrid, and poses every
  /// quarter cell (yaw interpolated along the shortest arc, as OMPL's SE2 does) checked with
  /// the validity predicate (none on guessed ground).
  PathMetrics evaluate(const Path& path) const;

 private:
  TerrainModel model_;
  CostGrid search_grid_, eval_grid_;
  MaskLayer guessed_;  ///< 1 = guessed ground; empty when the map is fully known
  bool onGuessedGround(const Eigen::Vector2d& p) const;
};

/// Poses along a polyline with each vertex's yaw pointing along its outgoing segment (the last
/// keeps the previous one, or `final_yaw` when given).
Path polylineToPath(const std::vector<Eigen::Vector2d>& points, double final_yaw = NAN);

}  // namespace terranav
