#include "terranav/robot/pose_validity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/error.hpp"
#include "terranav/robot/tip_over.hpp"
#include "terranav/terrain/footprint_disk.hpp"

namespace terranav {

void ValidityParams::validate(const std::string& source) const {
  TERRANAV_REQUIRE(std::isfinite(min_tip_over_margin_rad) && min_tip_over_margin_rad >= 0.0 &&
                       min_tip_over_margin_rad < M_PI_2,
                   source, "min_tip_over_margin_rad", "must be in [0, pi/2)",
                   toText(min_tip_over_margin_rad));
}

const char* toString(PoseFault fault) {
  switch (fault) {
    case PoseFault::kNone:
      return "valid";
    case PoseFault::kOffMap:
      return "off_map";
    case PoseFault::kUnknown:
      return "unknown";
    case PoseFault::kUntraversable:
      return "untraversable";
    case PoseFault::kSlope:
      return "slope";
    case PoseFault::kRoughness:
      return "roughness";
    case PoseFault::kTipOver:
      return "tip_over";
    case PoseFault::kChassis:
      return "chassis";
  }
  return "?";
}

PoseValidity::PoseValidity(const ElevationMap& map, const TerrainLayers& layers,
                           const RobotParams& robot, const ValidityParams& params)
    : map_(map), layers_(layers), robot_(robot), params_(params) {
  robot_.validate("validity robot");
  params_.validate();
  const int nx = map.sizeX(), ny = map.sizeY();
  const auto sized = [&](const auto& m) { return m.rows() == nx && m.cols() == ny; };
  TERRANAV_REQUIRE(sized(layers.slope_rad) && sized(layers.roughness_m) &&
                       sized(layers.traversable) && sized(layers.distance_to_untraversable_m),
                   "validity", "layers", "terrain layers do not match the map size",
                   toText(nx) + "x" + toText(ny));
  const bool allow = params_.allow_unknown;
  const double res = map.resolution();

  // Footprint disk all known and traversable <=> no blocked cell centre within r.
  MaskLayer ok(nx, ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix)
      ok(ix, iy) = layers.traversable(ix, iy) && (allow || map.isKnown(ix, iy)) ? 1 : 0;
  const Eigen::MatrixXf blocked_distance = distanceToBlocked(ok, res);
  // Squared distances between cell centres are whole numbers of cells^2; the slack absorbs the
  // float rounding of the distance layer.
  const double r2_cells = diskSquaredLimit(robot_.footprint_radius_m / res) + 1e-3;
  const int reach = diskReach(robot_.footprint_radius_m / res);

  // Support-plane gradient by central differences over +-k cells (one-sided at the border).
  const int k = std::max(1, static_cast<int>(std::lround(robot_.footprint_radius_m / res)));
  grad_x_.resize(nx, ny);
  grad_y_.resize(nx, ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const int x0 = std::max(0, ix - k), x1 = std::min(nx - 1, ix + k);
      const int y0 = std::max(0, iy - k), y1 = std::min(ny - 1, iy + k);
      grad_x_(ix, iy) = x1 > x0 ? (map.at(x1, iy) - map.at(x0, iy)) / ((x1 - x0) * res) : 0.0f;
      grad_y_(ix, iy) = y1 > y0 ? (map.at(ix, y1) - map.at(ix, y0)) / ((y1 - y0) * res) : 0.0f;
    }

  fault_.resize(nx, ny);
  base_mask_.resize(nx, ny);
  all_yaws_mask_.resize(nx, ny);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      PoseFault f = PoseFault::kNone;
      const float slope = layers.slope_rad(ix, iy), rough = layers.roughness_m(ix, iy);
      if (!diskOnGrid(map.geometry(), ix, iy, reach))
        f = PoseFault::kOffMap;
      else if (!allow && !map.isKnown(ix, iy))
        f = PoseFault::kUnknown;
      else if (std::pow(blocked_distance(ix, iy) / res, 2) <= r2_cells)
        f = PoseFault::kUntraversable;
      else if (std::isnan(slope) || std::isnan(rough))
        f = allow ? PoseFault::kNone : PoseFault::kUnknown;
      else if (slope > robot_.max_slope_rad)
        f = PoseFault::kSlope;
      else if (rough > robot_.max_roughness_m)
        f = PoseFault::kRoughness;
      fault_(ix, iy) = static_cast<std::uint8_t>(f);
      base_mask_(ix, iy) = f == PoseFault::kNone ? 1 : 0;

      bool all = f == PoseFault::kNone;
      if (all && (params_.check_tip_over || params_.check_chassis)) {
        const SupportPlane plane = supportPlane(ix, iy);
        if (!plane.gradient.allFinite() || !std::isfinite(plane.origin.z())) {
          all = allow;
        } else {
          if (params_.check_tip_over) {
            const double tilt = std::atan(plane.gradient.norm());
            all = worstCaseTipOverMargin(robot_, tilt) > params_.min_tip_over_margin_rad;
          }
          if (all && params_.check_chassis) all = !chassisHitsTerrainAnyYaw(map, robot_, plane);
        }
      }
      all_yaws_mask_(ix, iy) = all ? 1 : 0;
    }
}

SupportPlane PoseValidity::supportPlane(int ix, int iy) const {
  SupportPlane plane;
  const Eigen::Vector2d c = map_.geometry().cellCenter({ix, iy});
  plane.origin = Eigen::Vector3d(c.x(), c.y(), map_.at(ix, iy));
  plane.gradient = Eigen::Vector2d(grad_x_(ix, iy), grad_y_(ix, iy));
  return plane;
}

PoseFault PoseValidity::check(const Pose2& pose) const {
  const auto cell = map_.geometry().cellAt(pose.position());
  if (!cell) return PoseFault::kOffMap;
  const int ix = cell->ix, iy = cell->iy;
  const PoseFault f = cellFault(ix, iy);
  if (f != PoseFault::kNone) return f;
  if (all_yaws_mask_(ix, iy)) return PoseFault::kNone;
  const SupportPlane plane = supportPlane(ix, iy);
  if (!plane.gradient.allFinite() || !std::isfinite(plane.origin.z()))
    return params_.allow_unknown ? PoseFault::kNone : PoseFault::kUnknown;
  if (params_.check_tip_over &&
      staticTipOver(robot_, plane.gradient, pose.yaw).margin_rad <= params_.min_tip_over_margin_rad)
    return PoseFault::kTipOver;
  if (params_.check_chassis && chassisHitsTerrain(map_, robot_, plane, pose.yaw))
    return PoseFault::kChassis;
  return PoseFault::kNone;
}

double PoseValidity::clearance(const Eigen::Vector2d& p) const {
  const auto cell = map_.geometry().cellAt(p);
  if (!cell) return 0.0;
  return layers_.distance_to_untraversable_m(cell->ix, cell->iy);
}

double PoseValidity::slope(const Eigen::Vector2d& p) const {
  const auto cell = map_.geometry().cellAt(p);
  if (!cell) return std::numeric_limits<double>::quiet_NaN();
  return layers_.slope_rad(cell->ix, cell->iy);
}

}  // namespace terranav
