#pragma once
// Per-state terrain costs over one map: the immutable model shared by MPPI (batch), the global
// planners (edge costs, OMPL objectives) and the experiment's safety check. Values are read
// with ONE nearest-cell lookup per state from a packed per-cell table built once from the
// terrain analysis layers (precomputed mode), or computed with the paper's literal per-point
// plane fit and nearest-untraversable search (reference mode, for tests and speed comparisons).
// Unknown (NaN) or off-map cells are collisions.

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "terranav/costs/cost_params.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

/// Terrain values at one state and what the active method makes of them.
struct TerrainState {
  float slope_rad = 0.0f;    ///< footprint plane-fit slope (NaN if unknown)
  float roughness_m = 0.0f;  ///< footprint plane-fit RMS residual (NaN if unknown)
  float clearance_m = 0.0f;  ///< distance to the nearest untraversable cell centre
  float st_value = 0.0f;     ///< Slope-Traversability per-state value in [0, 1]
  bool collision = false;    ///< collision under the active method (or unknown / off map)
  bool known = false;        ///< on the map with known layers
};

/// Per-state cost of one state: the weighted terrain terms (aggregation does not apply).
struct StateCost {
  double cost = 0.0;       ///< alpha_st st^beta, or alpha_s slope^beta + alpha_r rough^beta
  bool collision = false;  ///< +inf for planners
};

/// Immutable terrain cost model over a map and its analysis layers (thread-safe const use).
class TerrainCostModel {
 public:
  /// Packed per-cell entry read by the batch evaluator (one 16-byte load per state).
  struct Cell {
    float slope_rad;
    float roughness_m;
    float st_value;
    float collision;  ///< 1 for a collision cell under the active method, else 0
  };

  /// Keeps references to `map` and `layers` (they must outlive the model) and builds the table.
  /// Throws InputError if the layers do not match the map or the parameters are invalid.
  TerrainCostModel(const ElevationMap& map, const TerrainLayers& layers, const CostParams& params);

  const CostParams& params() const { return params_; }
  const ElevationMap& map() const { return map_; }
  const TerrainLayers& layers() const { return layers_; }

  /// Terrain values at a point with the configured evaluation mode.
  TerrainState stateAt(double x, double y) const;
  /// Terrain values with an explicit evaluation mode.
  TerrainState stateAt(double x, double y, TerrainEvaluation mode) const;
  /// Weighted per-state terrain cost (planner use: treat collision as +inf).
  StateCost stateCost(double x, double y) const;
  /// Cost of a straight segment for planners: integral over its length of
  /// (1 + terrain state cost) ds, sampled every half cell (ends included); +inf if any sample
  /// is a collision. Its per-metre minimum is minCostPerMetre() (admissible heuristic).
  double segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Lower bound of segmentCost per metre of length (1).
  static constexpr double minCostPerMetre() { return 1.0; }

  /// Index into table() of the cell containing (x, y); offMapIndex() when off the map.
  std::int32_t cellIndex(float x, float y) const {
    const float fx = (x - origin_x_) * inv_resolution_;
    const float fy = (y - origin_y_) * inv_resolution_;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < size_x_f_ && fy < size_y_f_)) return off_map_index_;
    return static_cast<std::int32_t>(fx) + size_x_ * static_cast<std::int32_t>(fy);
  }
  /// The packed table; the entry at offMapIndex() is a collision.
  const std::vector<Cell>& table() const { return table_; }
  std::int32_t offMapIndex() const { return off_map_index_; }

  /// Slope-Traversability per-state value for a clearance d (shared by both modes).
  float slopeTraversabilityValue(float clearance_m) const;

 private:
  TerrainState fromValues(float slope, float rough, float clearance, bool known) const;

  const ElevationMap& map_;
  const TerrainLayers& layers_;
  CostParams params_;
  std::vector<Cell> table_;
  float origin_x_ = 0.0f, origin_y_ = 0.0f, inv_resolution_ = 1.0f;
  float size_x_f_ = 0.0f, size_y_f_ = 0.0f;
  std::int32_t size_x_ = 0;
  std::int32_t off_map_index_ = 0;
};

}  // namespace terranav
