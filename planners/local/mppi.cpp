#include "terranav/planners/local/mppi.hpp"

#include <algorithm>
#include <cmath>
#include <thread>

#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/param_table.hpp"

namespace terranav {

struct MppiController::Block {
  int offset = 0;  ///< first sample of this block in the full batch
  RandomEngine rng;
  RolloutBatch batch;
  CostScratch scratch;
  Eigen::ArrayXf costs;
};

namespace {

const ParamTable<MppiParams>& mppiTable() {
  static const ParamTable<MppiParams> table =
      ParamTable<MppiParams>()
          .integer("batch_size", &MppiParams::batch_size, 1)
          .integer("time_steps", &MppiParams::time_steps, 1)
          .integer("iteration_count", &MppiParams::iteration_count, 1)
          .number("model_dt", &MppiParams::model_dt, ParamRange::kPositive)
          .number("temperature", &MppiParams::temperature, ParamRange::kPositive)
          .number("vx_std", &MppiParams::vx_std, ParamRange::kNonNegative)
          .number("wz_std", &MppiParams::wz_std, ParamRange::kNonNegative)
          .flag("warm_start", &MppiParams::warm_start)
          .flag("predefined_cold_start", &MppiParams::predefined_cold_start)
          .flag("predefined_every_step", &MppiParams::predefined_every_step)
          .flag("include_mean_sample", &MppiParams::include_mean_sample)
          .number("escape_distance", &MppiParams::escape_distance, ParamRange::kNonNegative)
          .integer("threads", &MppiParams::threads, 1)
          .integer("seed", &MppiParams::seed, 0)
          .check([](const MppiParams& p, const std::string& source) {
            TERRANAV_REQUIRE(p.threads <= p.batch_size, source, "threads",
                             "must be between 1 and batch_size", toText(p.threads));
            // The rollout arrays are batch_size x time_steps per field: bounded before allocating.
            SizeBudget::require(static_cast<double>(p.batch_size) * p.time_steps,
                                sizeBudget().samples, "samples (batch_size x time_steps)", source,
                                "batch_size");
            SizeBudget::require(
                static_cast<double>(p.batch_size) * p.time_steps * p.iteration_count,
                20 * sizeBudget().samples, "samples (batch_size x time_steps x iteration_count)",
                source, "iteration_count");
          });
  return table;
}

}  // namespace

void MppiParams::validate(const std::string& source) const {
  mppiTable().validate(*this, source);
  limits.validate(source);
}

MppiParams readMppiParams(const ConfigNode& node, const MppiParams& defaults) {
  MppiParams p = defaults;
  mppiTable().readStrict(node, p);
  p.validate(node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return p;
}

void writeMppiParams(const MppiParams& params, std::ostream& out, const std::string& indent) {
  mppiTable().write(params, out, indent);
}

MppiController::MppiController(const TrajectoryCost& cost, const MppiParams& params)
    : cost_(&cost), params_(params), model_((params.validate(), params.limits)) {
  const int k = params_.batch_size, t = params_.time_steps;
  const int n = params_.threads;
  for (int b = 0; b < n; ++b) {
    auto block = std::make_unique<Block>();
    block->offset = k * b / n;
    const int size = k * (b + 1) / n - block->offset;
    block->batch.resize(size, t);
    block->scratch = cost_->makeScratch(size);
    block->costs.resize(size);
    blocks_.push_back(std::move(block));
  }
  for (Eigen::ArrayXf* a : {&mean_v_, &mean_w_, &last_v_, &last_w_}) a->setZero(t);
  weights_.resize(k);
  reset(params_.seed);
}

MppiController::~MppiController() = default;

void MppiController::setCost(const TrajectoryCost& cost) {
  cost_ = &cost;
  for (const auto& block : blocks_)
    block->scratch = cost_->makeScratch(static_cast<int>(block->costs.size()));
}

void MppiController::reset(std::uint64_t seed) {
  for (std::size_t b = 0; b < blocks_.size(); ++b)
    blocks_[b]->rng = RandomEngine(deriveSeed(seed, b));
  mean_v_.setZero();
  mean_w_.setZero();
  cold_ = true;
}

void MppiController::sampleAndScore(Block& block, bool first_block, bool first, bool cold,
                                    const Pose2& pose, const Twist& current,
                                    const CostContext& context) {
  RolloutBatch& b = block.batch;
  const int size = b.samples();
  const int steps = b.steps();
  block.rng.fillNormal(Eigen::Map<Eigen::ArrayXf>(b.v.data(), b.v.size()));
  block.rng.fillNormal(Eigen::Map<Eigen::ArrayXf>(b.w.data(), b.w.size()));
  const float sv = static_cast<float>(params_.vx_std), sw = static_cast<float>(params_.wz_std);
  for (int t = 0; t < steps; ++t) {
    b.v.col(t) = b.v.col(t) * sv + mean_v_[t];
    b.w.col(t) = b.w.col(t) * sw + mean_w_[t];
  }
  int fixed = 0;
  if (first_block && params_.include_mean_sample) {
    b.v.row(0) = mean_v_.transpose();
    b.w.row(0) = mean_w_.transpose();
    fixed = 1;
  }
  const bool predefined =
      first && ((cold && params_.predefined_cold_start) || params_.predefined_every_step);
  if (first_block && predefined) {
    // Constant-control sequences give a cold start a spread of arcs to choose from.
    const float vmax = static_cast<float>(params_.limits.v_max_mps);
    const float wmax = static_cast<float>(params_.limits.w_max_radps);
    const float vs[] = {vmax, 0.5f * vmax};
    const float ws[] = {-wmax,       -0.6f * wmax, -0.3f * wmax, -0.1f * wmax, 0.0f,
                        0.1f * wmax, 0.3f * wmax,  0.6f * wmax,  wmax};
    for (float v : vs) {
      for (float w : ws) {
        if (fixed >= size) break;
        b.v.row(fixed).setConstant(v);
        b.w.row(fixed).setConstant(w);
        ++fixed;
      }
    }
  }
  model_.rollout(pose, current, params_.model_dt, b);
  cost_->evaluate(b, context, block.scratch, block.costs);
}

MppiCommand MppiController::computeCommand(const Pose2& pose, const Twist& current,
                                           const Path& reference, const Pose2& goal) {
  CostContext context;
  context.reference = &reference;
  context.goal = goal;
  context.dt = params_.model_dt;
  MppiCommand out;
  // No escape from a state on an untraversable cell: there a wheel may already hang over an
  // edge, and stopping is the safer failure.
  if (params_.escape_distance > 0.0 && cost_->terrain().stateAt(pose.x, pose.y).collision &&
      cost_->terrain().clearanceAt(pose.x, pose.y) > 0.0f) {
    context.escape_m = params_.escape_distance;
    context.escape_from = pose;
    out.escaping = true;
  }
  const int steps = params_.time_steps;
  const float inv_temperature = static_cast<float>(1.0 / params_.temperature);
  for (int it = 0; it < params_.iteration_count; ++it) {
    const bool cold = cold_ && it == 0;
    const bool first = it == 0;
    if (blocks_.size() == 1) {
      sampleAndScore(*blocks_[0], true, first, cold, pose, current, context);
    } else {
      std::vector<std::thread> workers;
      workers.reserve(blocks_.size() - 1);
      for (std::size_t b = 1; b < blocks_.size(); ++b)
        workers.emplace_back(
            [&, b] { sampleAndScore(*blocks_[b], false, first, cold, pose, current, context); });
      sampleAndScore(*blocks_[0], true, first, cold, pose, current, context);
      for (std::thread& w : workers) w.join();
    }
    int free = 0;
    for (const auto& block : blocks_) {
      weights_.segment(block->offset, block->costs.size()) = block->costs;
      free += static_cast<int>((block->scratch.collision == 0.0f).count());
    }
    // A non-finite cost must never reach the weights: it counts as the worst sample.
    weights_ = weights_.isFinite().select(weights_, std::numeric_limits<float>::max());
    const float min_cost = weights_.minCoeff();
    out.min_cost = min_cost;
    out.collision_free = free;
    if (free == 0) {
      // Every sample collides: stop and start cold next time.
      out.twist = Twist{};
      out.status = MppiStatus::kAllCollision;
      out.escaping = false;
      mean_v_.setZero();
      mean_w_.setZero();
      last_v_.setZero();
      last_w_.setZero();
      cold_ = true;
      return out;
    }
    // Softmax with the minimum subtracted: w_k = exp(-(S_k - min S) / lambda) / sum_j w_j.
    weights_ = (-(weights_ - min_cost) * inv_temperature).exp();
    weights_ /= weights_.sum();
    mean_v_.setZero();
    mean_w_.setZero();
    for (const auto& block : blocks_) {
      const auto w = weights_.segment(block->offset, block->costs.size()).matrix();
      mean_v_.matrix().noalias() += block->batch.v.matrix().transpose() * w;
      mean_w_.matrix().noalias() += block->batch.w.matrix().transpose() * w;
    }
  }
  cold_ = false;
  last_v_ = mean_v_;
  last_w_ = mean_w_;
  out.twist = model_.limit(Twist{mean_v_[0], mean_w_[0]}, current, params_.model_dt);
  out.status = MppiStatus::kOk;
  if (params_.warm_start) {
    // Shift by one step; the last command is repeated.
    for (int t = 0; t + 1 < steps; ++t) {
      mean_v_[t] = mean_v_[t + 1];
      mean_w_[t] = mean_w_[t + 1];
    }
  } else {
    mean_v_.setZero();
    mean_w_.setZero();
  }
  return out;
}

const char* toString(MppiStatus status) {
  return status == MppiStatus::kOk ? "ok" : "all_collision";
}

}  // namespace terranav
