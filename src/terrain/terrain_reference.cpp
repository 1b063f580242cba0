#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/LU>

namespace terranav {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

PlaneFit referencePlaneFit(const ElevationMap& map, const Eigen::Vector2d& center, double radius_m,
                           bool allow_unknown) {
  PlaneFit fit;
  if (!(std::isfinite(radius_m) && radius_m > 0.0) || map.sizeX() == 0 || map.sizeY() == 0)
    return fit;
  const GridGeometry& geo = map.geometry();
  // The points of B_r: (x, y) relative to the centre, z the cell's elevation.
  std::vector<Eigen::Vector3d> points;
  for (const CellIndex& cell : diskCells(geo, center, radius_m)) {
    if (!map.isKnown(cell.ix, cell.iy)) {
      if (!allow_unknown) return fit;
      continue;
    }
    const Eigen::Vector2d d = geo.cellCenter(cell) - center;
    points.emplace_back(d.x(), d.y(), map.at(cell.ix, cell.iy));
  }
  fit.point_count = static_cast<int>(points.size());
  if (points.size() < 3) return fit;

  // Least squares (LSM) through the normal equations A^T A (a, b, c) = A^T z, A rows (x, y, 1).
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d row(p.x(), p.y(), 1.0);
    ata += row * row.transpose();
    atz += row * p.z();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(ata);
  if (lu.rank() < 3) return fit;
  const Eigen::Vector3d abc = lu.solve(atz);
  fit.a = abc.x();
  fit.b = abc.y();
  fit.c = abc.z();
  // Paper: slope = arccos((a, b, -1) / |(a, b, -1)| . (0, 0, 1)) taken as the angle between the
  // normal line and +z; sigma = sqrt(1/|B| sum (a x + b y + c - z)^2 / (a^2 + b^2 + 1)).
  const double norm2 = fit.a * fit.a + fit.b * fit.b + 1.0;
  fit.slope_rad = std::acos(1.0 / std::sqrt(norm2));
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double e = fit.a * p.x() + fit.b * p.y() + fit.c - p.z();
    sum += e * e / norm2;
  }
  fit.roughness_m = std::sqrt(sum / static_cast<double>(points.size()));
  fit.valid = true;
  return fit;
}

double referenceNeighbourStep(const ElevationMap& map, const Eigen::Vector2d& center,
                              double radius_m) {
  const std::vector<CellIndex> cells = diskCells(map.geometry(), center, radius_m);
  if (cells.empty()) return kNaN;
  // Membership of the disk over its bounding box.
  int x0 = cells[0].ix, x1 = x0, y0 = cells[0].iy, y1 = y0;
  for (const CellIndex& c : cells) {
    x0 = std::min(x0, c.ix);
    x1 = std::max(x1, c.ix);
    y0 = std::min(y0, c.iy);
    y1 = std::max(y1, c.iy);
  }
  const int w = x1 - x0 + 1;
  std::vector<char> inside(static_cast<std::size_t>(w) * (y1 - y0 + 1), 0);
  for (const CellIndex& c : cells)
    inside[(c.ix - x0) + static_cast<std::size_t>(c.iy - y0) * w] = 1;
  const auto in = [&](int ix, int iy) {
    return ix >= x0 && ix <= x1 && iy >= y0 && iy <= y1 &&
           inside[(ix - x0) + static_cast<std::size_t>(iy - y0) * w] != 0;
  };
  double best = kNaN;
  for (const CellIndex& c : cells)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = c.ix + dx, ny = c.iy + dy;
        if ((dx == 0 && dy == 0) || !in(nx, ny)) continue;
        if (!map.isKnown(c.ix, c.iy) || !map.isKnown(nx, ny)) continue;
        const double step = std::fabs(static_cast<double>(map.at(c.ix, c.iy)) - map.at(nx, ny));
        if (std::isnan(best) || step > best) best = step;
      }
  return best;
}

double referenceMaxHeightStd(const ElevationMap& map, const Eigen::Vector2d& center,
                             double radius_m) {
  double best = kNaN;
  for (const CellIndex& c : diskCells(map.geometry(), center, radius_m)) {
    if (!map.isKnown(c.ix, c.iy)) continue;
    const float var = map.variance()(c.ix, c.iy);
    // A known cell without a valid variance (NaN or negative) counts as +inf.
    const double sd = var >= 0.0f ? std::sqrt(static_cast<double>(var)) : kInf;
    if (std::isnan(best) || sd > best) best = sd;
  }
  return best;
}

double referenceDistanceToBlocked(const MaskLayer& free_mask, const GridGeometry& geometry,
                                  const Eigen::Vector2d& center) {
  const int nx = static_cast<int>(free_mask.rows());
  const int ny = static_cast<int>(free_mask.cols());
  if (nx == 0 || ny == 0) return kInf;
  // Start at the cell containing the centre (the nearest cell when it is off the map).
  const Eigen::Vector2d q = (center - geometry.origin) / geometry.resolution;
  const int cx = std::clamp(static_cast<int>(std::floor(q.x())), 0, nx - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(q.y())), 0, ny - 1);
  const Eigen::Vector2d c0 = geometry.cellCenter({cx, cy});
  const double offset = (center - c0).cwiseAbs().maxCoeff();
  const int max_ring = std::max({cx, nx - 1 - cx, cy, ny - 1 - cy});
  double best = kInf;
  for (int k = 0; k <= max_ring; ++k) {
    // Every centre of ring k is k cells from c0 along some axis: at least k res - offset away.
    if (k * geometry.resolution - offset > best) break;
    for (int iy = cy - k; iy <= cy + k; ++iy) {
      if (iy < 0 || iy >= ny) continue;
      const bool edge_row = iy == cy - k || iy == cy + k;
      const int step = edge_row ? 1 : 2 * k;
      for (int ix = cx - k; ix <= cx + k; ix += std::max(step, 1)) {
        if (ix < 0 || ix >= nx || free_mask(ix, iy) != 0) continue;
        best = std::min(best, (geometry.cellCenter({ix, iy}) - center).norm());
      }
    }
  }
  return best;
}

}  // namespace terranav
