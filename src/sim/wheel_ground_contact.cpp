#include "terranav/sim/wheel_ground_contact.hpp"

#include <cmath>
#include <limits>
#include <utility>

namespace terranav {
namespace {

// Any unit vector perpendicular to the unit vector a.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d other =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(other).normalized();
}

// Unit direction in the rim's plane (perpendicular to the unit axle) closest to `towards`.
Eigen::Vector3d inRimPlane(const Eigen::Vector3d& axle, const Eigen::Vector3d& towards) {
  const Eigen::Vector3d d = towards - towards.dot(axle) * axle;
  const double n = d.norm();
  return n > 1e-9 ? Eigen::Vector3d(d / n) : perpendicular(axle);
}

struct RimCandidate {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  double gap = std::numeric_limits<double>::infinity();  // height above the ground, vertical
  ElevationMap::SurfaceSample surface;
};

RimCandidate evaluate(const ElevationMap& map, const Eigen::Vector3d& point) {
  RimCandidate c;
  c.point = point;
  if (const auto s = map.surfaceAt(point.head<2>())) {
    c.gap = point.z() - s->height;
    c.surface = *s;
  }
  return c;
}

// The lower half of a rim in 22.5 degree steps: (cos, sin) of the angle from its lowest point.
constexpr double kC1 = 0.9238795325112867, kS1 = 0.3826834323650898;  // 22.5 degrees
constexpr double kC2 = 0.7071067811865476;                            // 45 degrees
constexpr std::pair<double, double> kLowerRim[] = {{0.0, -1.0}, {kS1, -kC1}, {kC2, -kC2},
                                                   {kC1, -kS1}, {1.0, 0.0},  {kC1, kS1},
                                                   {kC2, kC2},  {kS1, kC1},  {0.0, 1.0}};

WheelGroundContact deepestRimPoint(const ElevationMap& map, const Eigen::Vector3d& rim_centre,
                                   const Eigen::Vector3d& axle, double radius) {
  // The rim's lowest point and the direction along the rim from it.
  const Eigen::Vector3d down = inRimPlane(axle, -Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d along = axle.cross(down);
  RimCandidate best;
  for (const auto& [cos_phi, sin_phi] : kLowerRim) {
    const RimCandidate c = evaluate(map, rim_centre + radius * (cos_phi * down + sin_phi * along));
    if (c.gap < best.gap) best = c;
  }
  WheelGroundContact contact;
  if (!std::isfinite(best.gap)) return contact;
  // On the tangent plane at the best point, the rim's deepest point is where the rim's radius
  // points against the plane's normal; a few steps settle it on a smooth surface.
  for (int step = 0; step < 3; ++step) {
    const Eigen::Vector3d n(-best.surface.gradient.x(), -best.surface.gradient.y(), 1.0);
    const RimCandidate c = evaluate(map, rim_centre - radius * inRimPlane(axle, n.normalized()));
    if (!(c.gap < best.gap - 1e-12)) break;
    best = c;
  }
  const Eigen::Vector3d n =
      Eigen::Vector3d(-best.surface.gradient.x(), -best.surface.gradient.y(), 1.0).normalized();
  contact.point_on_wheel = best.point;
  contact.normal = n;
  contact.distance_m = best.gap * n.z();  // exact distance to the tangent plane
  contact.valid = true;
  return contact;
}

}  // namespace

std::array<WheelGroundContact, 2> wheelGroundContacts(const ElevationMap& ground,
                                                      const WheelGeometry& wheel) {
  const Eigen::Vector3d axle = wheel.axle.normalized();
  const Eigen::Vector3d half = 0.5 * wheel.width_m * axle;
  return {deepestRimPoint(ground, wheel.centre - half, axle, wheel.radius_m),
          deepestRimPoint(ground, wheel.centre + half, axle, wheel.radius_m)};
}

}  // namespace terranav
