#pragma once
// Differential-drive (unicycle) kinematics, one model shared by MPPI rollouts and the kinematic
// simulator. The authors' integration order at step dt: yaw += w dt first, then
// x += v cos(yaw) dt, y += v sin(yaw) dt.

#include <string>

#include <Eigen/Core>

#include "terranav/core/pose.hpp"

namespace terranav {

/// Velocity and acceleration limits of the (v, w) commands.
struct DiffDriveLimits {
  double v_min_mps = -0.5;   ///< most negative linear velocity (backward)
  double v_max_mps = 0.5;    ///< largest forward velocity
  double w_max_radps = 1.3;  ///< |w| limit
  double v_acc_max = 1.0;    ///< |dv/dt| limit, m/s^2 (authors' max_v_acc)
  double w_acc_max = 2.0;    ///< |dw/dt| limit, rad/s^2 (authors' max_w_acc)

  /// Throws InputError naming source and key for non-finite or impossible values.
  void validate(const std::string& source = "diff_drive") const;
};

/// Controls and states of a batch of rollouts, one Eigen array per field (samples x steps,
/// column-major: the samples of one time step are contiguous, so each step is a vector op).
struct RolloutBatch {
  Eigen::ArrayXXf v, w;       ///< commands applied at each step (limited in place)
  Eigen::ArrayXXf x, y, yaw;  ///< state after each step
  /// Allocates all arrays (call once; the control loop never reallocates).
  void resize(int samples, int steps);
  int samples() const { return static_cast<int>(v.rows()); }
  int steps() const { return static_cast<int>(v.cols()); }
};

/// The unicycle model with its limits.
class DiffDriveModel {
 public:
  explicit DiffDriveModel(const DiffDriveLimits& limits = {});
  const DiffDriveLimits& limits() const { return limits_; }

  /// One step of the authors' unicycle (no limits applied).
  static Pose2 step(const Pose2& pose, const Twist& command, double dt);
  /// Clamps a command to the velocity limits and to the acceleration limits from `previous`.
  Twist limit(const Twist& command, const Twist& previous, double dt) const;
  /// Applies limit() along each sample's sequence (from `current`) in place, then integrates all
  /// samples from `start`; allocation-free.
  void rollout(const Pose2& start, const Twist& current, double dt, RolloutBatch& batch) const;

 private:
  DiffDriveLimits limits_;
};

}  // namespace terranav
