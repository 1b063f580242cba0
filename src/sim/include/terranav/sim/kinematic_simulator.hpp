#pragma once
// Kinematic simulator of the authors' MPPI experiments: the unicycle of DiffDriveModel at a
// fixed step (0.1 s), commands clamped to the model's limits, every pose recorded; optionally a
// command delay, as a controller whose step takes that long. Also the stuck detector that tells
// a local minimum from a plain timeout.

#include "terranav/core/pose.hpp"
#include "terranav/robot/diff_drive.hpp"

namespace terranav {

/// Integrates commands with the shared diff-drive model and records the trajectory.
class KinematicSimulator {
 public:
  /// Starts at `start` at rest (copies the model); dt must be positive and the command delay in
  /// [0, dt) (InputError otherwise).
  KinematicSimulator(const DiffDriveModel& model, const Pose2& start, double dt = 0.1,
                     double command_delay_s = 0.0);

  /// Applies one command (clamped to the velocity and acceleration limits) for dt; with a command
  /// delay, the previous command stays in force for the delay and the new one for the rest.
  void step(const Twist& command);
  const Pose2& pose() const { return pose_; }
  const Twist& velocity() const { return velocity_; }
  int steps() const { return static_cast<int>(trajectory_.size()) - 1; }
  double time() const { return steps() * dt_; }
  double dt() const { return dt_; }
  /// Every pose so far, the start included.
  const Path& trajectory() const { return trajectory_; }

 private:
  DiffDriveModel model_;
  double dt_;
  double command_delay_s_;
  Pose2 pose_;
  Twist velocity_;
  Path trajectory_;
};

/// Flags a run as stuck when the best distance to the goal has not improved by
/// `min_progress_m` within the last `window_steps` steps.
class StuckDetector {
 public:
  StuckDetector(int window_steps = 200, double min_progress_m = 0.1);
  /// Feeds the distance to the goal after one step; returns true while stuck.
  bool update(double distance_to_goal_m);
  bool stuck() const { return stuck_; }

 private:
  int window_steps_;
  double min_progress_m_;
  double best_ = 0.0;
  int steps_since_best_ = 0;
  bool started_ = false;
  bool stuck_ = false;
};

}  // namespace terranav
