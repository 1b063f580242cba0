#pragma once
// Planar poses, velocity commands and paths in the map frame (x, y horizontal, yaw CCW from +x).

#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace terranav {

/// Planar pose: position in metres, yaw in radians.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  Eigen::Vector2d position() const { return {x, y}; }
};

/// Differential-drive command: linear velocity v (m/s), angular velocity w (rad/s).
struct Twist {
  double v = 0.0;
  double w = 0.0;
};

/// A sequence of poses.
using Path = std::vector<Pose2>;

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double angle_rad) {
  angle_rad = std::remainder(angle_rad, 2.0 * M_PI);
  return angle_rad <= -M_PI ? angle_rad + 2.0 * M_PI : angle_rad;
}

/// Euclidean distance between the positions of two poses.
inline double distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }

/// Sum of the straight segments between consecutive poses.
double pathLength(const Path& path);

/// Yaw of a unit quaternion with only a z rotation (x = y = 0), as in the authors' task files.
inline double yawFromQuaternion(double qz, double qw) { return 2.0 * std::atan2(qz, qw); }

/// A navigation task: start and goal poses.
struct NavTask {
  int id = 0;
  Pose2 start;
  Pose2 goal;
};

}  // namespace terranav
