#pragma once
// Chassis versus terrain. The robot rests on a support plane through its centre point; the
// chassis box (length x width) has its underside clearance_m above that plane, measured along
// the plane normal. The terrain is its cell-centre samples: the chassis collides when a known
// sample lies inside the prism over the chassis rectangle above the underside (a sample above
// the roof counts too: the surface between samples then passes through the box).
// Two implementations: direct grid queries (used by the planners: exact for this model and
// faster) and FCL (box against one tiny sphere per sample, the reference the tests compare to).

#include <Eigen/Core>

#include "terranav/core/pose.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Plane the robot stands on: z = origin.z + gradient . (p - origin.xy).
struct SupportPlane {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< (dz/dx, dz/dy)
};

/// Axes of the robot frame on a plane: in-plane forward f, in-plane left l, normal n (columns).
Eigen::Matrix3d robotAxesOnPlane(const Eigen::Vector2d& gradient, double yaw_rad);

/// Direct grid query: true if a known terrain sample lies in the chassis prism at heading yaw.
bool chassisHitsTerrain(const ElevationMap& map, const RobotParams& robot,
                        const SupportPlane& plane, double yaw_rad);

/// The same test with FCL (fcl::Box against fcl::Sphere samples of radius 1e-6 m).
bool chassisHitsTerrainFcl(const ElevationMap& map, const RobotParams& robot,
                           const SupportPlane& plane, double yaw_rad);

/// True if the chassis collides at some heading: a sample within the chassis' circumscribed
/// radius (in-plane) above the underside.
bool chassisHitsTerrainAnyYaw(const ElevationMap& map, const RobotParams& robot,
                              const SupportPlane& plane);

}  // namespace terranav
