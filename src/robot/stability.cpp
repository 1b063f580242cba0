#include "terranav/robot/stability.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

Attitude attitudeOf(const Eigen::Matrix3d& r) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch), R(2,1) / R(2,2) = tan(roll).
  Attitude a;
  a.pitch_rad = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  a.roll_rad = std::atan2(r(2, 1), r(2, 2));
  return a;
}

Attitude attitudeOnPlane(const Eigen::Vector2d& gradient, double yaw_rad) {
  return attitudeOf(robotAxesOnPlane(gradient, yaw_rad));
}

Eigen::Isometry3d basePoseOnTerrain(const ElevationMap& map, double radius_m, const Pose2& p) {
  const PlaneFit fit = referencePlaneFit(map, p.position(), radius_m, true);
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  double z = map.cellHeightAt(p.position()).value_or(0.0);
  if (fit.valid) {
    gradient = Eigen::Vector2d(fit.a, fit.b);
    z = fit.c;
  }
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = robotAxesOnPlane(gradient, p.yaw);
  base.translation() = Eigen::Vector3d(p.x, p.y, z);
  return base;
}

std::optional<SupportPlane> fitSupportPlane(const ElevationMap& map, const Eigen::Vector2d& p,
                                            double radius_m) {
  const PlaneFit fit = referencePlaneFit(map, p, radius_m);
  if (!fit.valid) return std::nullopt;
  SupportPlane plane;
  plane.origin = Eigen::Vector3d(p.x(), p.y(), fit.c);
  plane.gradient = Eigen::Vector2d(fit.a, fit.b);
  return plane;
}

const char* toString(SupportEdge edge) {
  switch (edge) {
    case SupportEdge::kLeft:
      return "left";
    case SupportEdge::kRear:
      return "rear";
    case SupportEdge::kRight:
      return "right";
    case SupportEdge::kFront:
      return "front";
  }
  return "?";
}

RobotSupport robotSupport(const RobotParams& robot, const Eigen::Isometry3d& contact_frame) {
  const double a = 0.5 * robot.wheel_base_m, b = 0.5 * robot.track_width_m;
  RobotSupport s;
  s.axes = contact_frame.linear();
  const Eigen::Vector2d corner[4] = {{a, b}, {-a, b}, {-a, -b}, {a, -b}};
  for (int i = 0; i < 4; ++i)
    s.polygon.points[static_cast<std::size_t>(i)] =
        contact_frame * Eigen::Vector3d(corner[i].x(), corner[i].y(), 0.0);
  s.com = contact_frame * Eigen::Vector3d(0.0, 0.0, robot.com_height_m);
  return s;
}

RobotSupport robotSupportOnPlane(const RobotParams& robot, const SupportPlane& plane,
                                 double yaw_rad) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = robotAxesOnPlane(plane.gradient, yaw_rad);
  frame.translation() = plane.origin;
  return robotSupport(robot, frame);
}

ForceAngleStability forceAngleStability(const SupportPolygon& polygon, const Eigen::Vector3d& com,
                                        const Eigen::Vector3d& gravity,
                                        const Eigen::Vector3d& acceleration, double mass_kg,
                                        const Eigen::Vector3d& moment_nm) {
  const Eigen::Vector3d f_r = mass_kg * (gravity - acceleration);
  ForceAngleStability out;
  out.min_angle_rad = INFINITY;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d& p = polygon.points[i];
    const Eigen::Vector3d& q = polygon.points[(i + 1) % 4];
    const Eigen::Vector3d axis = (q - p).normalized();
    const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - axis * axis.transpose();
    const Eigen::Vector3d l = across * (q - com);  // from the centre of mass to the axis
    const double l_norm = l.norm();
    const Eigen::Vector3d l_hat = l / l_norm;
    // The moment about the axis as the equivalent force at the centre of mass, normal to l.
    const Eigen::Vector3d n_i = axis * axis.dot(moment_nm);
    const Eigen::Vector3d f = across * f_r + l_hat.cross(n_i) / l_norm;
    const double f_norm = f.norm();
    double theta = 0.0;
    if (f_norm > 0.0 && l_norm > 0.0) {
      theta = std::acos(std::clamp(f.dot(l_hat) / f_norm, -1.0, 1.0));
      // f presses the body onto the support when its moment about the axis (applied at the
      // centre of mass) turns the body inwards: axis . (l x f) > 0.
      if (axis.dot(l.cross(f)) < 0.0) theta = -theta;
    }
    out.angle_rad[i] = theta;
    if (theta < out.min_angle_rad) {
      out.min_angle_rad = theta;
      out.critical_edge = static_cast<SupportEdge>(i);
    }
  }
  out.measure = out.min_angle_rad * f_r.norm();
  return out;
}

ForceAngleStability staticEdgeMargins(const RobotSupport& support) {
  return forceAngleStability(support.polygon, support.com, standardGravity(),
                             Eigen::Vector3d::Zero());
}

Eigen::Vector3d planarAcceleration(const Eigen::Matrix3d& axes, double v_mps, double w_radps,
                                   double dv_dt) {
  return dv_dt * axes.col(0) + v_mps * w_radps * axes.col(1);
}

StabilityState stabilityAtState(const RobotParams& robot, const SupportPlane& plane,
                                const Pose2& pose, const Twist& velocity, double dv_dt) {
  SupportPlane at = plane;
  at.origin = Eigen::Vector3d(
      pose.x, pose.y,
      plane.origin.z() + plane.gradient.dot(pose.position() - plane.origin.head<2>()));
  const RobotSupport support = robotSupportOnPlane(robot, at, pose.yaw);
  StabilityState s;
  s.attitude = attitudeOf(support.axes);
  s.static_margin = staticEdgeMargins(support);
  s.dynamic = forceAngleStability(support.polygon, support.com, standardGravity(),
                                  planarAcceleration(support.axes, velocity.v, velocity.w, dv_dt));
  return s;
}

}  // namespace terranav
