#pragma once
// Trajectory cost S(pi) = sum_i alpha_i S_i(pi)^beta_i (paper, "Path Following") over a whole
// rollout batch (MPPI critics) or over one trajectory. The two evaluations share the per-state
// kernels (term_kernels.hpp) and the terrain model's lookup, so they agree to float rounding.

#include <vector>

#include <Eigen/Core>

#include "terranav/core/pose.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/robot/diff_drive.hpp"

namespace terranav {

/// What a trajectory is scored against: the reference polyline (>= 1 point) and the goal.
struct CostContext {
  const Path* reference = nullptr;
  Pose2 goal;
  double dt = 0.1;  ///< step of the trajectory, s
};

/// Every term's value for one trajectory (after alpha * S^beta), plus the total.
struct TrajectoryCostBreakdown {
  double reference = 0.0, goal = 0.0, goal_angle = 0.0, backward = 0.0, control_effort = 0.0;
  double slope_traversability = 0.0, slope = 0.0, roughness = 0.0;
  bool collision = false;
  int first_collision_step = -1;
  double total = 0.0;
};

/// Preallocated per-sample accumulators of the batch evaluation (caller-owned scratch).
struct CostScratch {
  Eigen::ArrayXf reference, backward, effort, st, slope, roughness, collision;
  Eigen::ArrayXf segment_ax, segment_ay, segment_dx, segment_dy, segment_inv_len2;
  /// Allocates for `samples` and up to `max_segments` reference segments.
  void resize(int samples, int max_segments = 64);
};

/// Scores trajectories with the terrain model's parameters (immutable, shareable).
class TrajectoryCost {
 public:
  explicit TrajectoryCost(const TerrainCostModel& terrain) : terrain_(terrain) {}
  const TerrainCostModel& terrain() const { return terrain_; }
  const CostParams& params() const { return terrain_.params(); }

  /// Batch evaluation: total cost per sample into `total` (size = samples) and 1/0 collision
  /// flags into scratch.collision. No allocation when scratch is sized and the reference has at
  /// most the scratch's segment capacity.
  void evaluate(const RolloutBatch& batch, const CostContext& context, CostScratch& scratch,
                Eigen::ArrayXf& total) const;
  /// One trajectory: states after each control, and the controls.
  TrajectoryCostBreakdown evaluate(const std::vector<Pose2>& states,
                                   const std::vector<Twist>& controls,
                                   const CostContext& context) const;

 private:
  const TerrainCostModel& terrain_;
};

}  // namespace terranav
