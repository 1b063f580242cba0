#include "terranav/planners/local/mppi.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {

struct MppiController::Block {
  int offset = 0;  ///< first sample of this block in the full batch
  RandomEngine rng;
  RolloutBatch batch;
  CostScratch scratch;
  Eigen::ArrayXf costs;
};

void MppiParams::validate(const std::string& source) const {
  TERRANAV_REQUIRE(batch_size > 0, source, "batch_size", "must be positive", toText(batch_size));
  TERRANAV_REQUIRE(time_steps > 0, source, "time_steps", "must be positive", toText(time_steps));
  TERRANAV_REQUIRE(iteration_count > 0, source, "iteration_count", "must be positive",
                   toText(iteration_count));
  TERRANAV_REQUIRE(std::isfinite(model_dt) && model_dt > 0.0, source, "model_dt",
                   "must be positive", toText(model_dt));
  TERRANAV_REQUIRE(std::isfinite(temperature) && temperature > 0.0, source, "temperature",
                   "must be positive", toText(temperature));
  TERRANAV_REQUIRE(std::isfinite(vx_std) && vx_std >= 0.0, source, "vx_std",
                   "must be a finite number >= 0", toText(vx_std));
  TERRANAV_REQUIRE(std::isfinite(wz_std) && wz_std >= 0.0, source, "wz_std",
                   "must be a finite number >= 0", toText(wz_std));
  TERRANAV_REQUIRE(threads > 0 && threads <= batch_size, source, "threads",
                   "must be between 1 and batch_size", toText(threads));
  limits.validate(source);
}

MppiParams readMppiParams(const ConfigNode& node, const MppiParams& defaults) {
  node.allowOnly({"batch_size", "time_steps", "iteration_count", "model_dt", "temperature",
                  "vx_std", "wz_std", "vx_max", "vx_min", "wz_max", "ax_max", "az_max",
                  "warm_start", "predefined_cold_start", "predefined_every_step",
                  "include_mean_sample", "threads", "seed"});
  MppiParams p = defaults;
  node.read("batch_size", p.batch_size);
  node.read("time_steps", p.time_steps);
  node.read("iteration_count", p.iteration_count);
  node.read("model_dt", p.model_dt);
  node.read("temperature", p.temperature);
  node.read("vx_std", p.vx_std);
  node.read("wz_std", p.wz_std);
  node.read("vx_max", p.limits.v_max_mps);
  node.read("vx_min", p.limits.v_min_mps);
  node.read("wz_max", p.limits.w_max_radps);
  node.read("ax_max", p.limits.v_acc_max);
  node.read("az_max", p.limits.w_acc_max);
  node.read("warm_start", p.warm_start);
  node.read("predefined_cold_start", p.predefined_cold_start);
  node.read("predefined_every_step", p.predefined_every_step);
  node.read("include_mean_sample", p.include_mean_sample);
  node.read("threads", p.threads);
  node.read("seed", p.seed);
  p.validate(node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return p;
}

ControllerPreset loadControllerPreset(const std::string& path) {
  const ConfigNode root = ConfigNode::loadFile(path);
  root.allowOnly({"name", "description", "mppi", "costs", "terrain"});
  ControllerPreset preset;
  preset.source_file = path;
  root.read("name", preset.name);
  root.read("description", preset.description);
  if (root.has("mppi")) preset.mppi = readMppiParams(root.child("mppi"));
  if (root.has("costs")) preset.costs = readCostParams(root.child("costs"));
  if (root.has("terrain")) {
    const ConfigNode t = root.child("terrain");
    t.allowOnly({"footprint_radius_m", "sock_delta_m", "sock_lambda", "sock_alpha",
                 "unknown_is_traversable"});
    t.read("footprint_radius_m", preset.terrain.footprint_radius_m);
    t.read("sock_delta_m", preset.terrain.sock_delta_m);
    t.read("sock_lambda", preset.terrain.sock_lambda);
    t.read("sock_alpha", preset.terrain.sock_alpha);
    t.read("unknown_is_traversable", preset.terrain.unknown_is_traversable);
    preset.terrain.validate(path.c_str());
  }
  if (preset.name.empty()) preset.name = path;
  return preset;
}

std::string toYaml(const ControllerPreset& p) {
  std::ostringstream o;
  const auto term = [&](const char* key, const CostTerm& t) {
    o << "    " << key << ": {enabled: " << (t.enabled ? "true" : "false")
      << ", cost_weight: " << t.weight << ", cost_power: " << t.power << "}\n";
  };
  const MppiParams& m = p.mppi;
  const CostParams& c = p.costs;
  o << "name: " << p.name << "\n"
    << "mppi:\n"
    << "  batch_size: " << m.batch_size << "\n  time_steps: " << m.time_steps
    << "\n  iteration_count: " << m.iteration_count << "\n  model_dt: " << m.model_dt
    << "\n  temperature: " << m.temperature << "\n  vx_std: " << m.vx_std
    << "\n  wz_std: " << m.wz_std << "\n  vx_max: " << m.limits.v_max_mps
    << "\n  vx_min: " << m.limits.v_min_mps << "\n  wz_max: " << m.limits.w_max_radps
    << "\n  ax_max: " << m.limits.v_acc_max << "\n  az_max: " << m.limits.w_acc_max
    << "\n  warm_start: " << (m.warm_start ? "true" : "false")
    << "\n  predefined_cold_start: " << (m.predefined_cold_start ? "true" : "false")
    << "\n  predefined_every_step: " << (m.predefined_every_step ? "true" : "false")
    << "\n  include_mean_sample: " << (m.include_mean_sample ? "true" : "false")
    << "\n  threads: " << m.threads << "\n  seed: " << m.seed << "\n"
    << "costs:\n"
    << "    method: " << toString(c.method) << "\n    aggregation: " << toString(c.aggregation)
    << "\n    evaluation: " << toString(c.evaluation)
    << "\n    footprint_radius: " << c.footprint_radius_m
    << "\n    collision_cost: " << c.collision_cost
    << "\n    inflation_radius: " << c.inflation_radius_m
    << "\n    slope_crit: " << c.slope_crit_rad << "\n    roughness_crit: " << c.roughness_crit_m

    << "\n    goal_angle_threshold: " << c.goal_angle_threshold_m << "\n";
  // Written only when set: the default (false) keeps the text of the authors' presets as it was.
  if (c.require_clearance) o << "    require_clearance: true\n";
  term("reference", c.reference);
  term("goal", c.goal);
  term("goal_angle", c.goal_angle);
  term("backward", c.backward);
  term("control_effort", c.control_effort);
  term("slope_traversability", c.slope_traversability);
  term("slope", c.slope);
  term("roughness", c.roughness);
  o << "terrain:\n  footprint_radius_m: " << p.terrain.footprint_radius_m
    << "\n  sock_delta_m: " << p.terrain.sock_delta_m
    << "\n  sock_lambda: " << p.terrain.sock_lambda << "\n  sock_alpha: " << p.terrain.sock_alpha
    << "\n  unknown_is_traversable: " << (p.terrain.unknown_is_traversable ? "true" : "false")
    << "\n";
  return o.str();
}

MppiController::MppiController(const TrajectoryCost& cost, const MppiParams& params)
    : cost_(cost), params_(params), model_((params.validate(), params.limits)) {
  const int k = params_.batch_size, t = params_.time_steps;
  const int n = params_.threads;
  for (int b = 0; b < n; ++b) {
    auto block = std::make_unique<Block>();
    block->offset = k * b / n;
    const int size = k * (b + 1) / n - block->offset;
    block->batch.resize(size, t);
    block->scratch.resize(size);
    block->costs.resize(size);
    blocks_.push_back(std::move(block));
  }
  for (Eigen::ArrayXf* a : {&mean_v_, &mean_w_, &last_v_, &last_w_}) a->setZero(t);
  weights_.resize(k);
  reset(params_.seed);
}

MppiController::~MppiController() = default;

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
  cost_.evaluate(b, context, block.scratch, block.costs);
}

MppiCommand MppiController::computeCommand(const Pose2& pose, const Twist& current,
                                           const Path& reference, const Pose2& goal) {
  CostContext context;
  context.reference = &reference;
  context.goal = goal;
  context.dt = params_.model_dt;
  const int steps = params_.time_steps;
  const float inv_temperature = static_cast<float>(1.0 / params_.temperature);
  MppiCommand out;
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
