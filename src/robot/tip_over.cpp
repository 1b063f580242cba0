#include "terranav/robot/tip_over.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace terranav {

TipOverState staticTipOver(const RobotParams& robot, const Eigen::Vector2d& gradient,
                           double yaw_rad) {
  const Eigen::Vector3d n = Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
  // In-plane forward axis: the horizontal heading projected onto the plane.
  const Eigen::Vector3d heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d f = (heading - heading.dot(n) * n).normalized();
  const Eigen::Vector3d l = n.cross(f);
  // COM c + h n; along gravity -z it meets the plane at c + h n - (h / n_z) z, whose in-plane
  // components are -(h / n_z) f_z and -(h / n_z) l_z.
  const double h = robot.com_height_m;
  TipOverState s;
  s.forward_offset_m = -h * f.z() / n.z();
  s.lateral_offset_m = -h * l.z() / n.z();
  const double front =
      std::atan(0.5 * robot.wheel_base_m / h) - std::atan(std::fabs(s.forward_offset_m) / h);
  const double side =
      std::atan(0.5 * robot.track_width_m / h) - std::atan(std::fabs(s.lateral_offset_m) / h);
  s.margin_rad = std::min(front, side);
  return s;
}

double worstCaseTipOverMargin(const RobotParams& robot, double slope_rad) {
  const double h = robot.com_height_m;
  return std::min(std::atan(0.5 * robot.wheel_base_m / h),
                  std::atan(0.5 * robot.track_width_m / h)) -
         slope_rad;
}

}  // namespace terranav
