#pragma once
// The grid the global planners search and the one edge-cost evaluator they share: a mask of
// cells where the robot may stand (at every heading) and a per-metre cost per cell, piecewise
// constant over cells (nearest lookup, like the validity predicate). The cost of a straight
// segment is the exact integral of that field along it: sum over the cells it crosses of
// cost_per_m(cell) * (length of the segment inside the cell), found by an exact grid traversal
// (Amanatides and Woo) that also checks line of sight. A segment through a grid vertex touches
// the two cells beside it: it is blocked if either is (no corner cutting, as in MovingAI's
// octile benchmarks).

#include <cstdint>
#include <limits>
#include <vector>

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

/// A CostGrid's cost layer in one flat array padded by a blocked ring (+inf = blocked), so the
/// grid searches read one float per cell with no bounds checks, plus line of sight and cost
/// between two cell centres in exact integer arithmetic (ties at grid vertices are exact).
class PaddedCostField {
 public:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  /// Copies the grid's layers (the grid may change or go away afterwards).
  explicit PaddedCostField(const CostGrid& grid);

  int stride() const { return stride_; }
  /// Flat index of cell (ix, iy); -1 <= ix <= size_x and -1 <= iy <= size_y are valid.
  std::int32_t index(int ix, int iy) const { return (ix + 1) + stride_ * (iy + 1); }
  /// Cost per metre of a cell by flat index, +inf when blocked or outside the grid.
  float at(std::int32_t index) const { return cost_[static_cast<std::size_t>(index)]; }
  const float* data() const { return cost_.data(); }
  bool free(std::int32_t index) const { return at(index) < std::numeric_limits<float>::max(); }
  std::size_t size() const { return cost_.size(); }

  /// Cost of the segment between the centres of cells a and b (the same value as traceSegment
  /// between the two centres), or +inf when it is blocked or certainly costs more than budget
  /// (c_min per metre for the untraced rest): searches pass the cost they must beat.
  double centerSegmentCost(int ax, int ay, int bx, int by, double budget = kInf) const;

 private:
  std::vector<float> cost_;
  int stride_ = 0;
  double resolution_ = 1.0;
  double c_lower_ = 1.0;  ///< c_min less the tolerance CostGrid::validate allows
};

/// Uniform cost 1 per metre over a free mask (binary maps such as MovingAI's).
CostGrid uniformCostGrid(const GridGeometry& geometry, const MaskLayer& free);

/// Terrain grid: free = valid at every heading (validity.allYawsMask()) and not a collision of
/// the cost model; cost_per_m = 1 + the model's per-state terrain cost at the cell centre;
/// c_min = the least cost_per_m over free cells (at least TerrainCostModel::minCostPerMetre()):
/// the tightest constant that keeps c_min * distance admissible.
CostGrid terrainCostGrid(const PoseValidity& validity, const TerrainCostModel& costs);

}  // namespace terranav
