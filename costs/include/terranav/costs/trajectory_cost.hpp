#pragma once
// Trajectory cost S(pi) = sum_i alpha_i S_i(pi)^beta_i (paper, "Path Following") over a whole
// rollout batch (MPPI critics) or over one trajectory. Both run the same term kernels
// (cost_term.hpp) on the same terrain rows, the single trajectory as a batch of one, so they
// agree exactly.

#include <string>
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
  /// Escape from a collision state the robot is already in (0: off). When positive, a
  /// trajectory's leading collision states do not count while they lie within this distance
  /// (m) of `escape_from` and no closer to an untraversable cell than it
  /// (TerrainCostModel::clearanceAt); its first free state, or any other collision state, ends
  /// the escape, and every later collision state counts.
  double escape_m = 0.0;
  Pose2 escape_from;
};

/// Every active term's value for one trajectory (after alpha * S^beta), plus the total.
struct TrajectoryCostBreakdown {
  std::vector<std::string> names;  ///< active terms, in evaluation order
  std::vector<double> values;      ///< alpha S^beta per term
  bool collision = false;
  int first_collision_step = -1;
  double total = 0.0;
  /// A term's value by name (0 when the term is not active).
  double term(const std::string& name) const;
};

/// Preallocated per-sample accumulators of the batch evaluation (caller-owned scratch).
struct CostScratch {
  Eigen::ArrayXXf accumulators;  ///< samples x active terms
  Eigen::ArrayXf collision;      ///< 1 where a sample met a collision state
  Eigen::ArrayXf escaping;       ///< 1 while a sample is still escaping (CostContext::escape_m)
  std::vector<const float*> rows;
  std::vector<float> reference_rows;  ///< literal rows of the reference evaluation mode
  Eigen::ArrayXf segment_ax, segment_ay, segment_dx, segment_dy, segment_inv_len2;
  /// Allocates for `samples`, `terms` active terms, rows of `stride` floats and up to
  /// `max_segments` reference segments.
  void resize(int samples, int terms, int stride, int max_segments = 64);
};

/// Scores trajectories with the terrain model's terms (immutable, shareable).
class TrajectoryCost {
 public:
  explicit TrajectoryCost(const TerrainCostModel& terrain) : terrain_(terrain) {}
  const TerrainCostModel& terrain() const { return terrain_; }
  const CostParams& params() const { return terrain_.params(); }
  /// A scratch sized for `samples` (allocates; call once per user).
  CostScratch makeScratch(int samples) const;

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
  void accumulate(const RolloutBatch& batch, const CostContext& context, CostScratch& sc,
                  std::vector<int>* first_collision) const;
  double combine(const CostScratch& sc, int k, const TrajectoryEnd& end, double* values) const;

  const TerrainCostModel& terrain_;
};

}  // namespace terranav
