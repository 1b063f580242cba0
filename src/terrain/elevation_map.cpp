#include "terranav/terrain/elevation_map.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/error.hpp"

namespace terranav {

ElevationMap::ElevationMap(const GridGeometry& geometry) : geometry_(geometry) {
  geometry_.validate("elevation map");
  elevation_ = Eigen::MatrixXf::Constant(geometry.size_x, geometry.size_y,
                                         std::numeric_limits<float>::quiet_NaN());
  variance_ = Eigen::MatrixXf::Zero(geometry.size_x, geometry.size_y);
}

ElevationMap::ElevationMap(const GridGeometry& geometry, Eigen::MatrixXf elevation,
                           const std::string& source)
    : geometry_(geometry), elevation_(std::move(elevation)) {
  geometry_.validate(source);
  TERRANAV_REQUIRE(elevation_.rows() == geometry.size_x && elevation_.cols() == geometry.size_y,
                   "elevation map", "elevation", "layer size differs from the geometry",
                   toText(elevation_.rows()) + "x" + toText(elevation_.cols()));
  // NaN means unknown; an infinite or astronomic height is never a measurement, and would turn
  // slopes and costs into inf and NaN downstream.
  const float limit = static_cast<float>(kMaxExtentM);
  const float* z = elevation_.data();
  const float* bad = std::find_if(z, z + elevation_.size(), [limit](float v) {
    return !std::isnan(v) && !(std::abs(v) <= limit);
  });
  TERRANAV_REQUIRE(
      bad == z + elevation_.size(), source, "elevation",
      "heights must lie within " + toText(kMaxExtentM) + " m of zero (NaN marks unknown cells)",
      bad == z + elevation_.size() ? "" : toText(*bad));
  variance_ = Eigen::MatrixXf::Zero(geometry.size_x, geometry.size_y);
}

void ElevationMap::setOrigin(const Eigen::Vector2d& origin) {
  GridGeometry moved = geometry_;
  moved.origin = origin;
  moved.validate("elevation map");
  geometry_ = moved;
}

std::optional<double> ElevationMap::heightAt(const Eigen::Vector2d& p) const {
  const auto s = surfaceAt(p);
  return s ? std::optional<double>(s->height) : std::nullopt;
}

std::optional<ElevationMap::SurfaceSample> ElevationMap::surfaceAt(const Eigen::Vector2d& p) const {
  if (!geometry_.contains(p)) return std::nullopt;
  // Continuous index relative to cell centres, clamped to the outermost centres.
  const double fx = std::clamp((p.x() - geometry_.origin.x()) / geometry_.resolution - 0.5, 0.0,
                               static_cast<double>(sizeX() - 1));
  const double fy = std::clamp((p.y() - geometry_.origin.y()) / geometry_.resolution - 0.5, 0.0,
                               static_cast<double>(sizeY() - 1));
  const int x0 = std::min(static_cast<int>(fx), sizeX() - 1);
  const int y0 = std::min(static_cast<int>(fy), sizeY() - 1);
  const int x1 = std::min(x0 + 1, sizeX() - 1);
  const int y1 = std::min(y0 + 1, sizeY() - 1);
  const double tx = fx - x0;
  const double ty = fy - y0;
  const double z00 = elevation_(x0, y0), z10 = elevation_(x1, y0);
  const double z01 = elevation_(x0, y1), z11 = elevation_(x1, y1);
  if (std::isnan(z00) || std::isnan(z10) || std::isnan(z01) || std::isnan(z11)) return std::nullopt;
  SurfaceSample s;
  s.height = (1 - ty) * ((1 - tx) * z00 + tx * z10) + ty * ((1 - tx) * z01 + tx * z11);
  const double r = geometry_.resolution;
  s.gradient.x() = x1 > x0 ? ((1 - ty) * (z10 - z00) + ty * (z11 - z01)) / r : 0.0;
  s.gradient.y() = y1 > y0 ? ((1 - tx) * (z01 - z00) + tx * (z11 - z10)) / r : 0.0;
  return s;
}

std::optional<double> ElevationMap::cellHeightAt(const Eigen::Vector2d& p) const {
  const auto cell = geometry_.cellAt(p);
  if (!cell || !isKnown(cell->ix, cell->iy)) return std::nullopt;
  return elevation_(cell->ix, cell->iy);
}

long ElevationMap::knownCount() const {
  return static_cast<long>((elevation_.array() == elevation_.array()).count());
}

std::optional<std::pair<float, float>> ElevationMap::heightRange() const {
  float lo = std::numeric_limits<float>::infinity();
  float hi = -lo;
  for (Eigen::Index i = 0; i < elevation_.size(); ++i) {
    const float z = elevation_.data()[i];
    if (std::isnan(z)) continue;
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  if (lo > hi) return std::nullopt;
  return std::make_pair(lo, hi);
}

ElevationMap ElevationMap::submap(int ix0, int iy0, int nx, int ny) const {
  const int x_begin = std::clamp(ix0, 0, sizeX());
  const int y_begin = std::clamp(iy0, 0, sizeY());
  const int x_end = std::clamp(ix0 + nx, 0, sizeX());
  const int y_end = std::clamp(iy0 + ny, 0, sizeY());
  if (x_end <= x_begin || y_end <= y_begin) return {};
  GridGeometry g = geometry_;
  g.origin += geometry_.resolution * Eigen::Vector2d(x_begin, y_begin);
  g.size_x = x_end - x_begin;
  g.size_y = y_end - y_begin;
  ElevationMap out(g, elevation_.block(x_begin, y_begin, g.size_x, g.size_y));
  out.variance_ = variance_.block(x_begin, y_begin, g.size_x, g.size_y);
  out.georeference_ = georeference_;
  return out;
}

ElevationMap ElevationMap::submap(const Eigen::Vector2d& min_corner,
                                  const Eigen::Vector2d& max_corner) const {
  // Cells whose centres lie in [min, max]: ceil((min - origin)/res - 0.5) .. floor((max -
  // origin)/res - 0.5)
  const Eigen::Vector2d lo = (min_corner - geometry_.origin) / geometry_.resolution;
  const Eigen::Vector2d hi = (max_corner - geometry_.origin) / geometry_.resolution;
  const int x0 = static_cast<int>(std::ceil(lo.x() - 0.5));
  const int y0 = static_cast<int>(std::ceil(lo.y() - 0.5));
  const int x1 = static_cast<int>(std::floor(hi.x() - 0.5));
  const int y1 = static_cast<int>(std::floor(hi.y() - 0.5));
  return submap(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

}  // namespace terranav
