#pragma once
// Static tip-over margin of a robot standing on a support plane z = z0 + g . (p - p0).
// The centre of mass sits com_height_m above the plane centre along the plane normal n; its
// projection along gravity lands h * tan(theta) downhill of the centre. The robot tips about a
// support edge at distance d from the centre when that offset reaches d, i.e. when the tilt
// towards the edge reaches atan(d / h). Margin = min over edges of atan(d_e / h) - atan(s_e / h),
// s_e = the offset's component towards edge e (support rectangle wheel_base x track_width).

#include <Eigen/Core>

#include "terranav/robot/robot_params.hpp"

namespace terranav {

/// Offset of the centre-of-mass projection in the robot's plane frame, and the margin.
struct TipOverState {
  double forward_offset_m = 0.0;  ///< along the in-plane forward axis (+ = nose downhill)
  double lateral_offset_m = 0.0;  ///< along the in-plane left axis
  double margin_rad = 0.0;        ///< static margin; <= 0 means the robot tips over
};

/// Tip-over state on a plane of gradient (dz/dx, dz/dy) at heading yaw_rad.
TipOverState staticTipOver(const RobotParams& robot, const Eigen::Vector2d& gradient,
                           double yaw_rad);

/// Smallest static margin over every heading on a plane of slope slope_rad:
/// min(atan(wheel_base / 2h), atan(track_width / 2h)) - slope.
double worstCaseTipOverMargin(const RobotParams& robot, double slope_rad);

}  // namespace terranav
