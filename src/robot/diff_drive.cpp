#include "terranav/robot/diff_drive.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/core/eigen_packet_math.hpp"
#include "terranav/core/error.hpp"

namespace terranav {

void DiffDriveLimits::validate(const std::string& source) const {
  TERRANAV_REQUIRE(std::isfinite(v_max_mps) && v_max_mps > 0.0, source, "v_max_mps",
                   "must be positive", toText(v_max_mps));
  TERRANAV_REQUIRE(std::isfinite(v_min_mps) && v_min_mps <= 0.0, source, "v_min_mps",
                   "must be zero or negative", toText(v_min_mps));
  const std::pair<const char*, double> positive[] = {
      {"w_max_radps", w_max_radps}, {"v_acc_max", v_acc_max}, {"w_acc_max", w_acc_max}};
  for (const auto& [key, value] : positive)
    TERRANAV_REQUIRE(std::isfinite(value) && value > 0.0, source, key, "must be positive",
                     toText(value));
}

void RolloutBatch::resize(int samples, int steps) {
  for (Eigen::ArrayXXf* a : {&v, &w, &x, &y, &yaw}) a->resize(samples, steps);
}

DiffDriveModel::DiffDriveModel(const DiffDriveLimits& limits) : limits_(limits) {
  limits_.validate();
}

Pose2 DiffDriveModel::step(const Pose2& pose, const Twist& command, double dt) {
  Pose2 next;
  next.yaw = wrapAngle(pose.yaw + command.w * dt);
  next.x = pose.x + command.v * std::cos(next.yaw) * dt;
  next.y = pose.y + command.v * std::sin(next.yaw) * dt;
  return next;
}

Twist DiffDriveModel::limit(const Twist& command, const Twist& previous, double dt) const {
  const double dv = limits_.v_acc_max * dt;
  const double dw = limits_.w_acc_max * dt;
  Twist out;
  out.v = std::clamp(command.v, std::max(limits_.v_min_mps, previous.v - dv),
                     std::min(limits_.v_max_mps, previous.v + dv));
  out.w = std::clamp(command.w, std::max(-limits_.w_max_radps, previous.w - dw),
                     std::min(limits_.w_max_radps, previous.w + dw));
  // When the previous command lies outside the velocity limits the two bounds can cross.
  out.v = std::clamp(out.v, limits_.v_min_mps, limits_.v_max_mps);
  out.w = std::clamp(out.w, -limits_.w_max_radps, limits_.w_max_radps);
  return out;
}

void DiffDriveModel::rollout(const Pose2& start, const Twist& current, double dt,
                             RolloutBatch& batch) const {
  const int steps = batch.steps();
  const int samples = batch.samples();
  const float fdt = static_cast<float>(dt);
  const float v_lo = static_cast<float>(limits_.v_min_mps);
  const float v_hi = static_cast<float>(limits_.v_max_mps);
  const float w_hi = static_cast<float>(limits_.w_max_radps);
  const float dv = static_cast<float>(limits_.v_acc_max * dt);
  const float dw = static_cast<float>(limits_.w_acc_max * dt);
  for (int t = 0; t < steps; ++t) {
    auto v = batch.v.col(t);
    auto w = batch.w.col(t);
    if (t == 0) {
      const float pv = static_cast<float>(current.v), pw = static_cast<float>(current.w);
      v = v.max(std::max(v_lo, pv - dv)).min(std::min(v_hi, pv + dv));
      w = w.max(std::max(-w_hi, pw - dw)).min(std::min(w_hi, pw + dw));
    } else {
      v = v.max(batch.v.col(t - 1) - dv).min(batch.v.col(t - 1) + dv);
      w = w.max(batch.w.col(t - 1) - dw).min(batch.w.col(t - 1) + dw);
    }
    v = v.max(v_lo).min(v_hi);
    w = w.max(-w_hi).min(w_hi);
    // Unicycle, yaw first (authors' order); yaw is left unwrapped inside a rollout.
    if (t == 0)
      batch.yaw.col(0) = static_cast<float>(start.yaw) + w * fdt;
    else
      batch.yaw.col(t) = batch.yaw.col(t - 1) + w * fdt;
  }
  // Then positions, with the heading's cosine and sine parked in the x and y columns they are
  // added to (one fused pass, bit for bit Eigen's .cos() and .sin() assigned there).
  for (int t = 0; t < steps; ++t) {
    auto x = batch.x.col(t);
    auto y = batch.y.col(t);
    sinCosLikeEigen(batch.yaw.col(t).data(), samples, y.data(), eigenPacketSpan(y.data(), samples),
                    x.data(), eigenPacketSpan(x.data(), samples));
    const auto v = batch.v.col(t);
    if (t == 0) {
      x = static_cast<float>(start.x) + v * x * fdt;
      y = static_cast<float>(start.y) + v * y * fdt;
    } else {
      x = batch.x.col(t - 1) + v * x * fdt;
      y = batch.y.col(t - 1) + v * y * fdt;
    }
  }
}

}  // namespace terranav
