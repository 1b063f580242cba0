#pragma once
// The footprint disk on a grid, one definition for the terrain analysis, the robot's footprint
// and pose validity: a cell belongs to the disk of radius r around a point when its centre lies
// within r of it (closed disk). The bound carries a relative slack, so a centre at exactly r
// (e.g. 6 cells for r = 0.3 m at 5 cm, where 0.3 / 0.05 rounds below 6 in floating point)
// belongs to the disk.

#include <climits>
#include <vector>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"

namespace terranav {

/// Relative slack on the squared disk radius (see the file comment).
constexpr double kDiskRadiusSlack = 1e-9;

/// The squared radius, with the slack, that squared distances are compared with (same unit as
/// `radius`): a point at squared distance d2 from the centre is in the disk iff d2 <= this.
constexpr double diskSquaredLimit(double radius) {
  return radius * radius * (1.0 + kDiskRadiusSlack);
}

/// Half-widths of the disk of cell offsets of radius radius_cells (r / res): row dy
/// (|dy| <= half.size() - 1) holds the offsets |dx| <= half[|dy|]. Offsets are capped at `cap`
/// (a disk wider than the map is clipped to it anyway).
std::vector<int> diskHalfWidths(double radius_cells, int cap = INT_MAX);

/// The cells a disk of radius radius_cells (r / res) around a cell centre reaches along each axis
/// (diskHalfWidths(radius_cells)[0]).
int diskReach(double radius_cells);

/// Whether the disk of reach `reach` (diskReach) around cell (ix, iy) lies wholly on the grid:
/// the world ends at the map's edge, so a footprint must not hang over it.
inline bool diskOnGrid(const GridGeometry& g, int ix, int iy, int reach) {
  return ix >= reach && iy >= reach && ix < g.size_x - reach && iy < g.size_y - reach;
}

/// Offsets (dx, dy) of the disk around a cell centre, by rows of increasing dy, dx increasing.
std::vector<CellIndex> diskCellOffsets(double radius_cells);

/// Cells of the grid whose centres lie within radius_m of p (clipped to the grid), by rows of
/// increasing iy, ix increasing.
std::vector<CellIndex> diskCells(const GridGeometry& geometry, const Eigen::Vector2d& p,
                                 double radius_m);

}  // namespace terranav
