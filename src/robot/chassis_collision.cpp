#include "terranav/robot/chassis_collision.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <Eigen/Geometry>

namespace terranav {
namespace {

// Calls visit(sample) for every known cell-centre sample within horizontal radius_m of the plane
// origin; stops early and returns true when visit does.
template <typename Visit>
bool anySample(const ElevationMap& map, const Eigen::Vector3d& origin, double radius_m,
               Visit&& visit) {
  const GridGeometry& g = map.geometry();
  const double inv = 1.0 / g.resolution;
  const double qx = (origin.x() - g.origin.x()) * inv, qy = (origin.y() - g.origin.y()) * inv;
  const double rc = radius_m * inv;
  const int x0 = std::max(0, static_cast<int>(std::floor(qx - rc - 0.5)));
  const int x1 = std::min(g.size_x - 1, static_cast<int>(std::ceil(qx + rc - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(qy - rc - 0.5)));
  const int y1 = std::min(g.size_y - 1, static_cast<int>(std::ceil(qy + rc - 0.5)));
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const float z = map.at(ix, iy);
      if (std::isnan(z)) continue;
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (visit(Eigen::Vector3d(c.x(), c.y(), z))) return true;
    }
  return false;
}

double circumscribedRadius(const RobotParams& robot) {
  return 0.5 * std::hypot(robot.length_m, robot.width_m);
}

}  // namespace

Eigen::Matrix3d robotAxesOnPlane(const Eigen::Vector2d& gradient, double yaw_rad) {
  const Eigen::Vector3d n = Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
  const Eigen::Vector3d heading(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d f = (heading - heading.dot(n) * n).normalized();
  Eigen::Matrix3d axes;
  axes.col(0) = f;
  axes.col(1) = n.cross(f);
  axes.col(2) = n;
  return axes;
}

bool chassisHitsTerrain(const ElevationMap& map, const RobotParams& robot,
                        const SupportPlane& plane, double yaw_rad) {
  const Eigen::Matrix3d axes = robotAxesOnPlane(plane.gradient, yaw_rad);
  const double a = 0.5 * robot.length_m, b = 0.5 * robot.width_m;
  return anySample(map, plane.origin, circumscribedRadius(robot), [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = axes.transpose() * (p - plane.origin);
    return std::fabs(q.x()) <= a && std::fabs(q.y()) <= b && q.z() > robot.clearance_m;
  });
}

bool chassisHitsTerrainFcl(const ElevationMap& map, const RobotParams& robot,
                           const SupportPlane& plane, double yaw_rad) {
  // A prism tall enough to hold every sample above the underside.
  const auto range = map.heightRange();
  if (!range) return false;
  const double tall = 2.0 * (range->second - range->first) + robot.height_m + 1.0;
  const Eigen::Matrix3d axes = robotAxesOnPlane(plane.gradient, yaw_rad);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.linear() = axes;
  box_pose.translation() = plane.origin + (robot.clearance_m + 0.5 * tall) * axes.col(2);
  const fcl::CollisionObjectd box(std::make_shared<fcl::Boxd>(robot.length_m, robot.width_m, tall),
                                  box_pose);
  const auto sphere = std::make_shared<fcl::Sphered>(1e-6);
  // Same candidate samples as the grid query (horizontal circumscribed radius).
  return anySample(map, plane.origin, circumscribedRadius(robot), [&](const Eigen::Vector3d& p) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.translation() = p;
    const fcl::CollisionObjectd point(sphere, tf);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&box, &point, request, result);
    return result.isCollision();
  });
}

bool chassisHitsTerrainAnyYaw(const ElevationMap& map, const RobotParams& robot,
                              const SupportPlane& plane) {
  const Eigen::Matrix3d axes = robotAxesOnPlane(plane.gradient, 0.0);
  const double r = circumscribedRadius(robot);
  return anySample(map, plane.origin, r, [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d q = axes.transpose() * (p - plane.origin);
    return q.head<2>().squaredNorm() <= r * r && q.z() > robot.clearance_m;
  });
}

}  // namespace terranav
