#include "terranav/costs/trajectory_cost.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/core/error.hpp"

namespace terranav {

namespace {

/// Reference segments as (a, d, 1/|d|^2); a single point is a zero-length segment.
ReferenceSegments fillSegments(const Path& path, CostScratch& sc) {
  const int points = static_cast<int>(path.size());
  const int segments = std::max(1, points - 1);
  if (sc.segment_ax.size() < segments) {
    for (Eigen::ArrayXf* a :
         {&sc.segment_ax, &sc.segment_ay, &sc.segment_dx, &sc.segment_dy, &sc.segment_inv_len2})
      a->resize(segments);
  }
  for (int s = 0; s < segments; ++s) {
    const Pose2& a = path[static_cast<std::size_t>(s)];
    const Pose2& b = path[static_cast<std::size_t>(std::min(s + 1, points - 1))];
    const float dx = static_cast<float>(b.x - a.x), dy = static_cast<float>(b.y - a.y);
    const float len2 = dx * dx + dy * dy;
    sc.segment_ax[s] = static_cast<float>(a.x);
    sc.segment_ay[s] = static_cast<float>(a.y);
    sc.segment_dx[s] = dx;
    sc.segment_dy[s] = dy;
    sc.segment_inv_len2[s] = len2 > 0.0f ? 1.0f / len2 : 0.0f;
  }
  return {sc.segment_ax.data(), sc.segment_ay.data(),       sc.segment_dx.data(),
          sc.segment_dy.data(), sc.segment_inv_len2.data(), segments};
}

void requireReference(const CostContext& context) {
  TERRANAV_REQUIRE(context.reference && !context.reference->empty(), "trajectory cost", "reference",
                   "needs at least one reference point", "empty");
}

}  // namespace

double TrajectoryCostBreakdown::term(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return values[i];
  return 0.0;
}

void CostScratch::resize(int samples, int terms, int stride, int max_segments) {
  accumulators.resize(samples, std::max(1, terms));
  collision.resize(samples);
  escaping.resize(samples);
  rows.resize(static_cast<std::size_t>(samples));
  reference_rows.resize(static_cast<std::size_t>(samples) * static_cast<std::size_t>(stride));
  for (Eigen::ArrayXf* a : {&segment_ax, &segment_ay, &segment_dx, &segment_dy, &segment_inv_len2})
    a->resize(std::max(1, max_segments));
}

CostScratch TrajectoryCost::makeScratch(int samples) const {
  CostScratch sc;
  sc.resize(samples, static_cast<int>(terrain_.terms().size()), terrain_.stride());
  return sc;
}

void TrajectoryCost::accumulate(const RolloutBatch& batch, const CostContext& context,
                                CostScratch& sc, std::vector<int>* first_collision) const {
  const int samples = batch.samples();
  const int terms = static_cast<int>(terrain_.terms().size());
  const bool reference_mode = params().evaluation == TerrainEvaluation::kReference;
  if (sc.collision.size() != samples || sc.escaping.size() != samples ||
      sc.accumulators.cols() != std::max(1, terms) ||
      sc.reference_rows.size() != static_cast<std::size_t>(samples * terrain_.stride()))
    sc.resize(samples, terms, terrain_.stride());
  const ReferenceSegments segments = fillSegments(*context.reference, sc);
  sc.accumulators.setZero();
  sc.collision.setZero();
  const bool escape = context.escape_m > 0.0;
  sc.escaping.setConstant(escape ? 1.0f : 0.0f);
  const float escape_x = static_cast<float>(context.escape_from.x);
  const float escape_y = static_cast<float>(context.escape_from.y);
  const float escape2 = static_cast<float>(context.escape_m * context.escape_m);
  const float escape_clearance = escape ? terrain_.clearanceAt(escape_x, escape_y) : 0.0f;
  StepView step;
  step.samples = samples;
  step.dt = static_cast<float>(context.dt);
  step.aggregation = params().aggregation;
  step.reference = &segments;
  step.rows = sc.rows.data();
  const int flag = terrain_.stride() - 1;
  for (int t = 0; t < batch.steps(); ++t) {
    step.x = batch.x.col(t).data();
    step.y = batch.y.col(t).data();
    step.yaw = batch.yaw.col(t).data();
    step.v = batch.v.col(t).data();
    step.w = batch.w.col(t).data();
    const float** rows = sc.rows.data();
    if (reference_mode) {
      for (int k = 0; k < samples; ++k) {
        float* r = sc.reference_rows.data() + static_cast<std::size_t>(k) * terrain_.stride();
        terrain_.referenceRow(step.x[k], step.y[k], r);
        rows[k] = r;
      }
    } else {
      terrain_.rowsAt(step.x, step.y, samples, rows);
    }
    float* collision = sc.collision.data();
    float* escaping = sc.escaping.data();
    for (int k = 0; k < samples; ++k) {
      const float hit = rows[k][flag];
      if (escaping[k] > 0.0f) {
        const float ex = step.x[k] - escape_x, ey = step.y[k] - escape_y;
        if (hit > 0.0f && ex * ex + ey * ey <= escape2 &&
            terrain_.clearanceAt(step.x[k], step.y[k]) >= escape_clearance)
          continue;
        escaping[k] = 0.0f;
      }
      if (first_collision && hit > 0.0f && collision[k] == 0.0f) (*first_collision)[k] = t;
      collision[k] = std::max(collision[k], hit);
    }
    for (int i = 0; i < terms; ++i)
      terrain_.terms()[static_cast<std::size_t>(i)].model->accumulate(step, &sc.accumulators(0, i));
  }
}

double TrajectoryCost::combine(const CostScratch& sc, int k, const TrajectoryEnd& end,
                               double* values) const {
  double total = 0.0;
  const auto& terms = terrain_.terms();
  for (std::size_t i = 0; i < terms.size(); ++i) {
    const double v = terms[i].settings->apply(
        terms[i].model->finish(sc.accumulators(k, static_cast<int>(i)), end));
    if (values) values[i] = v;
    total += v;
  }
  if (sc.collision[k] > 0.0f) total += params().collision_cost;
  return total;
}

void TrajectoryCost::evaluate(const RolloutBatch& batch, const CostContext& context,
                              CostScratch& sc, Eigen::ArrayXf& total) const {
  requireReference(context);
  const int samples = batch.samples();
  if (total.size() != samples) total.resize(samples);
  accumulate(batch, context, sc, nullptr);
  const int last = batch.steps() - 1;
  TrajectoryEnd end;
  end.steps = batch.steps();
  end.goal = context.goal;
  for (int k = 0; k < samples; ++k) {
    end.x = batch.x(k, last);
    end.y = batch.y(k, last);
    end.yaw = batch.yaw(k, last);
    total[k] = static_cast<float>(combine(sc, k, end, nullptr));
  }
}

TrajectoryCostBreakdown TrajectoryCost::evaluate(const std::vector<Pose2>& states,
                                                 const std::vector<Twist>& controls,
                                                 const CostContext& context) const {
  requireReference(context);
  TERRANAV_REQUIRE(!states.empty() && states.size() == controls.size(), "trajectory cost", "states",
                   "needs one control per state and at least one state",
                   toText(states.size()) + " states, " + toText(controls.size()) + " controls");
  // The trajectory as a batch of one: the same kernels as MPPI's rollouts.
  const int steps = static_cast<int>(states.size());
  RolloutBatch batch;
  batch.resize(1, steps);
  for (int t = 0; t < steps; ++t) {
    batch.x(0, t) = static_cast<float>(states[static_cast<std::size_t>(t)].x);
    batch.y(0, t) = static_cast<float>(states[static_cast<std::size_t>(t)].y);
    batch.yaw(0, t) = static_cast<float>(states[static_cast<std::size_t>(t)].yaw);
    batch.v(0, t) = static_cast<float>(controls[static_cast<std::size_t>(t)].v);
    batch.w(0, t) = static_cast<float>(controls[static_cast<std::size_t>(t)].w);
  }
  CostScratch sc = makeScratch(1);
  std::vector<int> first_collision(1, -1);
  accumulate(batch, context, sc, &first_collision);
  TrajectoryCostBreakdown b;
  for (const ActiveTerm& t : terrain_.terms()) b.names.emplace_back(t.settings->spec->name);
  b.values.resize(b.names.size());
  TrajectoryEnd end{steps, batch.x(0, steps - 1), batch.y(0, steps - 1), batch.yaw(0, steps - 1),
                    context.goal};
  b.total = combine(sc, 0, end, b.values.data());
  b.collision = sc.collision[0] > 0.0f;
  b.first_collision_step = first_collision[0];
  return b;
}

}  // namespace terranav
