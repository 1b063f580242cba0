#include "terranav/terrain/footprint_disk.hpp"

#include <algorithm>
#include <cmath>

namespace terranav {
namespace {

// Largest integer k >= 0 with k * k <= limit (limit >= 0), exact despite sqrt rounding, but at
// most cap.
int floorSqrt(double limit, int cap) {
  if (std::sqrt(limit) >= cap) return cap;
  int k = static_cast<int>(std::floor(std::sqrt(limit)));
  while (k < cap && static_cast<double>(k + 1) * (k + 1) <= limit) ++k;
  while (k > 0 && static_cast<double>(k) * k > limit) --k;
  return k;
}

}  // namespace

std::vector<int> diskHalfWidths(double radius_cells, int cap) {
  const double limit = diskSquaredLimit(radius_cells);
  const int r = floorSqrt(limit, cap);
  std::vector<int> half(r + 1);
  for (int dy = 0; dy <= r; ++dy) half[dy] = floorSqrt(limit - static_cast<double>(dy) * dy, cap);
  return half;
}

int diskReach(double radius_cells) { return floorSqrt(diskSquaredLimit(radius_cells), INT_MAX); }

std::vector<CellIndex> diskCellOffsets(double radius_cells) {
  const std::vector<int> half = diskHalfWidths(radius_cells);
  const int r = static_cast<int>(half.size()) - 1;
  std::vector<CellIndex> offsets;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -half[std::abs(dy)]; dx <= half[std::abs(dy)]; ++dx) offsets.push_back({dx, dy});
  return offsets;
}

std::vector<CellIndex> diskCells(const GridGeometry& geometry, const Eigen::Vector2d& p,
                                 double radius_m) {
  std::vector<CellIndex> cells;
  const Eigen::Vector2d q = (p - geometry.origin) / geometry.resolution;
  const double rc = radius_m / geometry.resolution;
  const double limit = diskSquaredLimit(rc);
  // The bounding box, one cell wider than the slack could ever need.
  const int x0 = std::max(0, static_cast<int>(std::floor(q.x() - rc - 1.0)));
  const int x1 = std::min(geometry.size_x - 1, static_cast<int>(std::ceil(q.x() + rc)));
  const int y0 = std::max(0, static_cast<int>(std::floor(q.y() - rc - 1.0)));
  const int y1 = std::min(geometry.size_y - 1, static_cast<int>(std::ceil(q.y() + rc)));
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = ix + 0.5 - q.x(), dy = iy + 0.5 - q.y();
      if (dx * dx + dy * dy <= limit) cells.push_back({ix, iy});
    }
  return cells;
}

}  // namespace terranav
