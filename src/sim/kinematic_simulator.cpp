#include "terranav/sim/kinematic_simulator.hpp"

#include <cmath>

#include "terranav/core/error.hpp"

namespace terranav {

KinematicSimulator::KinematicSimulator(const DiffDriveModel& model, const Pose2& start, double dt,
                                       double command_delay_s)
    : model_(model), dt_(dt), command_delay_s_(command_delay_s), pose_(start) {
  TERRANAV_REQUIRE(std::isfinite(dt) && dt > 0.0, "kinematic simulator", "dt", "must be positive",
                   toText(dt));
  TERRANAV_REQUIRE(command_delay_s >= 0.0 && command_delay_s < dt, "kinematic simulator",
                   "command_delay_s", "must be in [0, dt)", toText(command_delay_s));
  TERRANAV_REQUIRE(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.yaw),
                   "kinematic simulator", "start", "must be finite",
                   toText(start.x) + " " + toText(start.y) + " " + toText(start.yaw));
  trajectory_.reserve(1024);
  trajectory_.push_back(pose_);
}

void KinematicSimulator::step(const Twist& command) {
  if (command_delay_s_ > 0.0) pose_ = DiffDriveModel::step(pose_, velocity_, command_delay_s_);
  velocity_ = model_.limit(command, velocity_, dt_);
  pose_ = DiffDriveModel::step(pose_, velocity_, dt_ - command_delay_s_);
  trajectory_.push_back(pose_);
}

StuckDetector::StuckDetector(int window_steps, double min_progress_m)
    : window_steps_(window_steps), min_progress_m_(min_progress_m) {
  TERRANAV_REQUIRE(window_steps > 0, "stuck detector", "window_steps", "must be positive",
                   toText(window_steps));
  TERRANAV_REQUIRE(std::isfinite(min_progress_m) && min_progress_m > 0.0, "stuck detector",
                   "min_progress_m", "must be positive", toText(min_progress_m));
}

bool StuckDetector::update(double distance_to_goal_m) {
  if (!started_ || distance_to_goal_m < best_ - min_progress_m_) {
    best_ = distance_to_goal_m;
    steps_since_best_ = 0;
    started_ = true;
  } else {
    ++steps_since_best_;
  }
  stuck_ = steps_since_best_ >= window_steps_;
  return stuck_;
}

}  // namespace terranav
