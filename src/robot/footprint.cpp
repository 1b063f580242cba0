#include "terranav/robot/footprint.hpp"

#include <cmath>

#include "terranav/terrain/footprint_disk.hpp"

namespace terranav {

std::vector<CellIndex> footprintCells(const GridGeometry& geometry, const Eigen::Vector2d& p,
                                      double radius_m) {
  return diskCells(geometry, p, radius_m);
}

std::vector<CellIndex> diskOffsets(double radius_m, double resolution) {
  return diskCellOffsets(radius_m / resolution);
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
