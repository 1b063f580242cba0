#include "terranav/costs/trajectory_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/error.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

using Cell = TerrainCostModel::Cell;

/// Terrain values of one state: one table lookup (precomputed) or the literal formulas.
inline Cell terrainCell(const TerrainCostModel& model, float x, float y) {
  if (model.params().evaluation == TerrainEvaluation::kPrecomputed)
    return model.table()[static_cast<std::size_t>(model.cellIndex(x, y))];
  const TerrainState s = model.stateAt(x, y);
  return Cell{std::isfinite(s.slope_rad) ? s.slope_rad : 0.0f,
              std::isfinite(s.roughness_m) ? s.roughness_m : 0.0f, s.st_value,
              s.collision ? 1.0f : 0.0f};
}

/// Reference segments as (a, d, 1/|d|^2); a single point is a zero-length segment.
int fillSegments(const Path& path, CostScratch& scratch) {
  const int points = static_cast<int>(path.size());
  const int segments = std::max(1, points - 1);
  if (scratch.segment_ax.size() < segments) {
    for (Eigen::ArrayXf* a : {&scratch.segment_ax, &scratch.segment_ay, &scratch.segment_dx,
                              &scratch.segment_dy, &scratch.segment_inv_len2})
      a->resize(segments);
  }
  for (int s = 0; s < segments; ++s) {
    const Pose2& a = path[static_cast<std::size_t>(s)];
    const Pose2& b = path[static_cast<std::size_t>(std::min(s + 1, points - 1))];
    const float dx = static_cast<float>(b.x - a.x), dy = static_cast<float>(b.y - a.y);
    const float len2 = dx * dx + dy * dy;
    scratch.segment_ax[s] = static_cast<float>(a.x);
    scratch.segment_ay[s] = static_cast<float>(a.y);
    scratch.segment_dx[s] = dx;
    scratch.segment_dy[s] = dy;
    scratch.segment_inv_len2[s] = len2 > 0.0f ? 1.0f / len2 : 0.0f;
  }
  return segments;
}

inline float referenceDistance(float x, float y, const CostScratch& sc, int segments) {
  float best = std::numeric_limits<float>::infinity();
  for (int s = 0; s < segments; ++s)
    best = std::min(best, kernels::pointSegmentDistance2(x, y, sc.segment_ax[s], sc.segment_ay[s],
                                                         sc.segment_dx[s], sc.segment_dy[s],
                                                         sc.segment_inv_len2[s]));
  return std::sqrt(best);
}

/// Combines the per-trajectory aggregates into the breakdown (alpha S^beta per term).
TrajectoryCostBreakdown combine(const CostParams& p, float ref_sum, float backward_sum,
                                float effort_sum, float st, float slope, float rough,
                                bool collision, int steps, float last_x, float last_y,
                                float last_yaw, const Pose2& goal) {
  TrajectoryCostBreakdown b;
  const double inv_steps = 1.0 / std::max(1, steps);
  b.reference = p.reference.apply(ref_sum * inv_steps);
  const double goal_dist = std::hypot(last_x - goal.x, last_y - goal.y);
  b.goal = p.goal.apply(goal_dist);
  if (goal_dist < p.goal_angle_threshold_m)
    b.goal_angle =
        p.goal_angle.apply(kernels::angleDistance(last_yaw, static_cast<float>(goal.yaw)));
  b.backward = p.backward.apply(backward_sum);
  b.control_effort = p.control_effort.apply(effort_sum * inv_steps);
  if (p.method == TerrainMethod::kSlopeTraversability) {
    b.slope_traversability = p.slope_traversability.apply(st);
  } else if (p.method == TerrainMethod::kSlopeRoughness) {
    b.slope = p.slope.apply(slope);
    b.roughness = p.roughness.apply(rough);
  }
  b.collision = collision;
  b.total = b.reference + b.goal + b.goal_angle + b.backward + b.control_effort +
            b.slope_traversability + b.slope + b.roughness + (collision ? p.collision_cost : 0.0);
  return b;
}

template <bool kSum>
inline float aggregate(float acc, float value) {
  if constexpr (kSum)
    return acc + value;
  else
    return std::max(acc, value);
}

template <bool kSum>
void accumulateBatch(const TerrainCostModel& model, const RolloutBatch& batch, float dt,
                     int segments, CostScratch& sc) {
  const CostParams& p = model.params();
  const int samples = batch.samples();
  const float inv_sv = static_cast<float>(1.0 / p.effort_v_scale_mps);
  const float inv_sw = static_cast<float>(1.0 / p.effort_w_scale_radps);
  const bool terrain = p.method != TerrainMethod::kNone;
  const bool effort = p.control_effort.enabled;
  for (int t = 0; t < batch.steps(); ++t) {
    const float* xs = batch.x.col(t).data();
    const float* ys = batch.y.col(t).data();
    const float* vs = batch.v.col(t).data();
    const float* ws = batch.w.col(t).data();
    for (int k = 0; k < samples; ++k) {
      sc.reference[k] += referenceDistance(xs[k], ys[k], sc, segments);
      sc.backward[k] += kernels::backwardDistance(vs[k], dt);
      if (effort) sc.effort[k] += kernels::controlEffort(vs[k], ws[k], inv_sv, inv_sw);
    }
    if (!terrain) {
      // Off-map states are still collisions.
      for (int k = 0; k < samples; ++k)
        sc.collision[k] = std::max(
            sc.collision[k],
            model.table()[static_cast<std::size_t>(model.cellIndex(xs[k], ys[k]))].collision);
      continue;
    }
    for (int k = 0; k < samples; ++k) {
      const Cell c = terrainCell(model, xs[k], ys[k]);
      sc.st[k] = aggregate<kSum>(sc.st[k], c.st_value);
      sc.slope[k] = aggregate<kSum>(sc.slope[k], c.slope_rad);
      sc.roughness[k] = aggregate<kSum>(sc.roughness[k], c.roughness_m);
      sc.collision[k] = std::max(sc.collision[k], c.collision);
    }
  }
}

}  // namespace

void CostScratch::resize(int samples, int max_segments) {
  for (Eigen::ArrayXf* a : {&reference, &backward, &effort, &st, &slope, &roughness, &collision})
    a->resize(samples);
  for (Eigen::ArrayXf* a : {&segment_ax, &segment_ay, &segment_dx, &segment_dy, &segment_inv_len2})
    a->resize(std::max(1, max_segments));
}

void TrajectoryCost::evaluate(const RolloutBatch& batch, const CostContext& context,
                              CostScratch& sc, Eigen::ArrayXf& total) const {
  TERRANAV_REQUIRE(context.reference && !context.reference->empty(), "trajectory cost", "reference",
                   "needs at least one reference point", "empty");
  const int samples = batch.samples();
  const int steps = batch.steps();
  if (sc.reference.size() != samples) sc.resize(samples);
  if (total.size() != samples) total.resize(samples);
  const int segments = fillSegments(*context.reference, sc);
  for (Eigen::ArrayXf* a :
       {&sc.reference, &sc.backward, &sc.effort, &sc.st, &sc.slope, &sc.roughness, &sc.collision})
    a->setZero();
  const float dt = static_cast<float>(context.dt);
  if (params().aggregation == Aggregation::kSum)
    accumulateBatch<true>(terrain_, batch, dt, segments, sc);
  else
    accumulateBatch<false>(terrain_, batch, dt, segments, sc);
  const int last = steps - 1;
  for (int k = 0; k < samples; ++k) {
    total[k] = static_cast<float>(combine(params(), sc.reference[k], sc.backward[k], sc.effort[k],
                                          sc.st[k], sc.slope[k], sc.roughness[k],
                                          sc.collision[k] > 0.0f, steps, batch.x(k, last),
                                          batch.y(k, last), batch.yaw(k, last), context.goal)
                                      .total);
  }
}

TrajectoryCostBreakdown TrajectoryCost::evaluate(const std::vector<Pose2>& states,
                                                 const std::vector<Twist>& controls,
                                                 const CostContext& context) const {
  TERRANAV_REQUIRE(context.reference && !context.reference->empty(), "trajectory cost", "reference",
                   "needs at least one reference point", "empty");
  TERRANAV_REQUIRE(!states.empty() && states.size() == controls.size(), "trajectory cost", "states",
                   "needs one control per state and at least one state",
                   toText(states.size()) + " states, " + toText(controls.size()) + " controls");
  const CostParams& p = params();
  CostScratch sc;
  sc.resize(1, static_cast<int>(context.reference->size()));
  const int segments = fillSegments(*context.reference, sc);
  const bool sum = p.aggregation == Aggregation::kSum;
  const float dt = static_cast<float>(context.dt);
  const float inv_sv = static_cast<float>(1.0 / p.effort_v_scale_mps);
  const float inv_sw = static_cast<float>(1.0 / p.effort_w_scale_radps);
  float ref = 0, back = 0, eff = 0, st = 0, slope = 0, rough = 0;
  bool collision = false;
  int first_collision = -1;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const float x = static_cast<float>(states[i].x), y = static_cast<float>(states[i].y);
    const float v = static_cast<float>(controls[i].v), w = static_cast<float>(controls[i].w);
    ref += referenceDistance(x, y, sc, segments);
    back += kernels::backwardDistance(v, dt);
    if (p.control_effort.enabled) eff += kernels::controlEffort(v, w, inv_sv, inv_sw);
    const Cell c = p.method == TerrainMethod::kNone
                       ? terrain_.table()[static_cast<std::size_t>(terrain_.cellIndex(x, y))]
                       : terrainCell(terrain_, x, y);
    if (p.method != TerrainMethod::kNone) {
      st = sum ? st + c.st_value : std::max(st, c.st_value);
      slope = sum ? slope + c.slope_rad : std::max(slope, c.slope_rad);
      rough = sum ? rough + c.roughness_m : std::max(rough, c.roughness_m);
    }
    if (c.collision > 0.0f && !collision) {
      collision = true;
      first_collision = static_cast<int>(i);
    }
  }
  const Pose2& last = states.back();
  TrajectoryCostBreakdown b =
      combine(p, ref, back, eff, st, slope, rough, collision, static_cast<int>(states.size()),
              static_cast<float>(last.x), static_cast<float>(last.y), static_cast<float>(last.yaw),
              context.goal);
  b.first_collision_step = first_collision;
  return b;
}

}  // namespace terranav
