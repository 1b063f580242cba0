#pragma once
// The robot's footprint on the grid: the disk of cells evaluated for terrain limits, and the
// chassis rectangle. The disk is the terrain analysis' footprint disk
// (terranav/terrain/footprint_disk.hpp): the cells whose centres lie within r of p.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/core/pose.hpp"

namespace terranav {

/// Cells of the grid whose centres lie within radius_m of p (clipped to the grid).
std::vector<CellIndex> footprintCells(const GridGeometry& geometry, const Eigen::Vector2d& p,
                                      double radius_m);

/// Offsets (dx, dy) of the cells whose centres lie within radius_m of a cell centre.
std::vector<CellIndex> diskOffsets(double radius_m, double resolution);

/// Corners of a length x width rectangle centred at the pose, counter-clockwise from front-left.
std::array<Eigen::Vector2d, 4> rectangleCorners(const Pose2& pose, double length_m, double width_m);

}  // namespace terranav
