#pragma once

#include <array>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// A cylindrical wheel: centre, unit axle direction, radius and width (world frame).
struct WheelGeometry {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d axle = Eigen::Vector3d::UnitY();
  double radius_m = 0.04;
  double width_m = 0.03;
};

/// Where one rim edge of a wheel meets the ground.
struct WheelGroundContact {
  Eigen::Vector3d point_on_wheel = Eigen::Vector3d::Zero();  // world
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();         // the ground's, out of the ground
  double distance_m = 0.0;  // along the normal; negative where the rim is below the ground
  bool valid = false;       // false off the map
};

/// The point of each rim edge (the wheel's two circular edges, at +-width/2 along the axle)
/// that lies deepest below the bilinear surface of `ground`, with the surface normal there.
/// A wheel on a plane touches it with its lower rim edge, so on a plane the result is exact;
/// a step one cell wide is a steep facet of the same surface. The search samples the lower half
/// of each rim, then moves to the tangent plane's deepest rim point while that is deeper.
/// Index 0 is the edge at -width/2, index 1 the edge at +width/2.
std::array<WheelGroundContact, 2> wheelGroundContacts(const ElevationMap& ground,
                                                      const WheelGeometry& wheel);

}  // namespace terranav
