#include "terranav/robot/footprint.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

std::vector<CellIndex> footprintCells(const GridGeometry& geometry, const Eigen::Vector2d& p,
                                      double radius_m) {
  std::vector<CellIndex> cells;
  const double r = radius_m * (1.0 + kDiskRadiusSlack);
  const Eigen::Vector2d q = (p - geometry.origin) / geometry.resolution;
  const double rc = r / geometry.resolution;
  const int x0 = std::max(0, static_cast<int>(std::floor(q.x() - rc - 0.5)));
  const int x1 = std::min(geometry.size_x - 1, static_cast<int>(std::ceil(q.x() + rc - 0.5)));
  const int y0 = std::max(0, static_cast<int>(std::floor(q.y() - rc - 0.5)));
  const int y1 = std::min(geometry.size_y - 1, static_cast<int>(std::ceil(q.y() + rc - 0.5)));
  for (int iy = y0; iy <= y1; ++iy)
    for (int ix = x0; ix <= x1; ++ix) {
      const double dx = ix + 0.5 - q.x(), dy = iy + 0.5 - q.y();
      if (dx * dx + dy * dy <= rc * rc) cells.push_back({ix, iy});
    }
  return cells;
}

std::vector<CellIndex> diskOffsets(double radius_m, double resolution) {
  std::vector<CellIndex> offsets;
  const double rc = radius_m * (1.0 + kDiskRadiusSlack) / resolution;
  const int n = static_cast<int>(std::floor(rc));
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx)
      if (dx * dx + dy * dy <= rc * rc) offsets.push_back({dx, dy});
  return offsets;
}

std::array<Eigen::Vector2d, 4> rectangleCorners(const Pose2& pose, double length_m,
                                                double width_m) {
  const Eigen::Vector2d f(std::cos(pose.yaw), std::sin(pose.yaw));
  const Eigen::Vector2d l(-f.y(), f.x());
  const Eigen::Vector2d c = pose.position();
  const double a = 0.5 * length_m, b = 0.5 * width_m;
  return {c + a * f + b * l, c - a * f + b * l, c - a * f - b * l, c + a * f - b * l};
}

}  // namespace terranav
