#pragma once
// The grid the global planners search and the one edge-cost evaluator they share: a mask of
// cells where the robot may stand (at every heading) and a per-metre cost per cell, piecewise
// constant over cells (nearest lookup, like the validity predicate). The cost of a straight
// segment is the exact integral of that field along it: sum over the cells it crosses of
// cost_per_m(cell) * (length of the segment inside the cell), found by an exact grid traversal
// (Amanatides and Woo) that also checks line of sight. A segment through a grid vertex touches
// the two cells beside it: it is blocked if either is (no corner cutting, as in MovingAI's
// octile benchmarks).

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

class PoseValidity;
class TerrainCostModel;

/// Free mask and per-metre cost over one grid geometry; cost_per_m >= c_min on free cells.
struct CostGrid {
  GridGeometry geometry;
  MaskLayer free;              ///< 1 = the robot may stand in the cell at every heading
  Eigen::MatrixXf cost_per_m;  ///< cost per metre of travel inside the cell
  double c_min = 1.0;          ///< lower bound of cost_per_m (admissible heuristics: c_min d)

  bool isFree(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < geometry.size_x && iy < geometry.size_y && free(ix, iy);
  }
  /// Throws InputError if the layers do not match the geometry or a free cell costs < c_min.
  void validate(const char* source = "cost grid") const;
};

/// Result of tracing one straight segment through the grid.
struct SegmentTrace {
  bool free = false;  ///< every crossed cell (and both cells at a crossed vertex) is free
  double cost = 0.0;  ///< integral of cost_per_m along the segment (valid when free)
};

/// Exact traversal from a to b (map frame); off-grid points are blocked.
SegmentTrace traceSegment(const CostGrid& grid, const Eigen::Vector2d& a, const Eigen::Vector2d& b);

/// Cost of a polyline (sum of traceSegment costs); +inf if any segment is blocked.
double polylineCost(const CostGrid& grid, const std::vector<Eigen::Vector2d>& points);

/// Uniform cost 1 per metre over a free mask (binary maps such as MovingAI's).
CostGrid uniformCostGrid(const GridGeometry& geometry, const MaskLayer& free);

/// Terrain grid: free = valid at every heading (validity.allYawsMask()) and not a collision of
/// the cost model; cost_per_m = 1 + the model's per-state terrain cost at the cell centre;
/// c_min = TerrainCostModel::minCostPerMetre().
CostGrid terrainCostGrid(const PoseValidity& validity, const TerrainCostModel& costs);

}  // namespace terranav
