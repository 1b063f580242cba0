#pragma once
// Per-state terrain costs over one map: the immutable model shared by MPPI (batch), the global
// planners (edge costs, OMPL objectives) and the experiments' safety checks. It holds the
// evaluator of every active cost term (cost_term.hpp) and, for the terrain terms, a packed
// per-cell table built once from the analysis layers: row = one value per terrain term, then
// the collision flag; one nearest-cell lookup per state reads it (precomputed mode). The
// reference mode computes the inputs with the paper's literal per-point plane fit and
// nearest-untraversable search instead (tests and speed comparisons). A state on an unknown (NaN)
// cell, or whose footprint disk leaves the map, is a collision; each terrain term reads the
// unknown cells around a state as its settings' unknown_cells says (cost_params.hpp).

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "terranav/costs/cost_params.hpp"
#include "terranav/costs/cost_term.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

/// Most terrain terms one model evaluates at once.
constexpr int kMaxTerrainTerms = 8;

/// Terrain values at one state and what the active terms make of them.
struct TerrainState {
  TerrainInputs inputs;    ///< terrain inputs (NaN if unknown or not needed)
  bool collision = false;  ///< collision under the active terms (or unknown, footprint off map)
  bool known = false;      ///< on the map with a known cell
  int value_count = 0;     ///< number of active terrain terms
  std::array<float, kMaxTerrainTerms> values{};  ///< per terrain term, in evaluation order
};

/// Per-state cost of one state: the weighted terrain terms (aggregation does not apply).
struct StateCost {
  double cost = 0.0;       ///< sum over terrain terms of alpha value^beta
  bool collision = false;  ///< +inf for planners
};

/// One active term: its settings and evaluator.
struct ActiveTerm {
  const TermSettings* settings = nullptr;  ///< points into the model's own CostParams
  std::unique_ptr<CostTermModel> model;
};

/// The TerrainNeed bits of the active terrain terms of `params` (builds their evaluators; throws
/// InputError like the cost model for impossible values).
unsigned terrainNeeds(const CostParams& params);

/// Immutable terrain cost model over a map and its analysis layers (thread-safe const use).
class TerrainCostModel {
 public:
  /// Keeps references to `map` and `layers` (they must outlive the model) and builds the term
  /// evaluators and the table. Throws InputError if the layers do not match the map or the
  /// parameters are invalid.
  TerrainCostModel(const ElevationMap& map, const TerrainLayers& layers, const CostParams& params);
  ~TerrainCostModel();
  TerrainCostModel(const TerrainCostModel&) = delete;
  TerrainCostModel& operator=(const TerrainCostModel&) = delete;

  const CostParams& params() const { return params_; }
  const ElevationMap& map() const { return map_; }
  const TerrainLayers& layers() const { return layers_; }
  /// Every active term in registry order (terrain and general).
  const std::vector<ActiveTerm>& terms() const { return terms_; }
  /// Index into terms() of an active term, or -1.
  int termIndex(const std::string& name) const;

  /// Terrain values at a point with the configured evaluation mode.
  TerrainState stateAt(double x, double y) const;
  /// Terrain values with an explicit evaluation mode.
  TerrainState stateAt(double x, double y, TerrainEvaluation mode) const;
  /// Value of one terrain term at a point (0 if the term is not active).
  float termValue(const std::string& name, double x, double y) const;
  /// Distance (m) from the cell of (x, y) to the nearest untraversable cell, in the reading of
  /// the terms that test clearance (the lowest when they differ; the analysis layer when no
  /// term does); 0 off the map. How deep a collision state lies, for an escape from it.
  float clearanceAt(double x, double y) const;
  /// Weighted per-state terrain cost (planner use: treat collision as +inf).
  StateCost stateCost(double x, double y) const;
  /// Cost of a straight segment for planners: integral over its length of
  /// (1 + terrain state cost) ds, sampled every half cell (ends included); +inf if any sample
  /// is a collision. Its per-metre minimum is minCostPerMetre() (admissible heuristic).
  double segmentCost(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;
  /// Lower bound of segmentCost per metre of length (1).
  static constexpr double minCostPerMetre() { return 1.0; }

  /// Index of the cell containing (x, y) in table rows; offMapIndex() when off the map.
  std::int32_t cellIndex(float x, float y) const {
    const float fx = (x - origin_x_) * inv_resolution_;
    const float fy = (y - origin_y_) * inv_resolution_;
    if (!(fx >= 0.0f && fy >= 0.0f && fx < size_x_f_ && fy < size_y_f_)) return off_map_index_;
    return static_cast<std::int32_t>(fx) + size_x_ * static_cast<std::int32_t>(fy);
  }
  /// Table row of a cell: one value per terrain term, then the collision flag (1 or 0).
  const float* row(std::int32_t index) const {
    return table_.data() + static_cast<std::size_t>(index) * stride_;
  }
  /// rows[k] = row(cellIndex(x[k], y[k])) for k < n.
  void rowsAt(const float* x, const float* y, int n, const float** rows) const;
  /// Floats per row (terrain terms + 1); the collision flag sits at stride() - 1.
  int stride() const { return stride_; }
  std::int32_t offMapIndex() const { return off_map_index_; }
  /// The row of literal (reference-mode) values at a point, written into `out` (stride floats).
  void referenceRow(float x, float y, float* out) const;

 private:
  /// The inputs from the analysis layers, or from the known-only ones (`known_only`).
  TerrainInputs inputsAt(int ix, int iy, double x, double y, TerrainEvaluation mode,
                         bool known_only) const;
  /// Both readings of one state (equal when the model has no separate known-only layers).
  TerrainState evaluate(int ix, int iy, double x, double y, TerrainEvaluation mode) const;
  /// Throws InputError when an active term needs an optional layer the analysis did not make.
  void requireOptionalLayer(unsigned need, const Eigen::MatrixXf& layer, const char* name,
                            const char* flag) const;
  void buildTable();

  const ElevationMap& map_;
  const TerrainLayers& layers_;
  CostParams params_;
  std::vector<ActiveTerm> terms_;
  std::vector<const CostTermModel*> terrain_terms_;
  std::vector<UnknownCells> unknown_cells_;  ///< per terrain term
  unsigned needs_ = kNeedsNothing;
  /// True when some term reads the known-only layers and they differ from the analysis layers.
  bool separate_known_only_ = false;
  /// Which readings of the clearance the terms that test it use (clearanceAt).
  bool clearance_reads_strict_ = false, clearance_reads_known_ = false;
  std::vector<float> table_;
  int stride_ = 1;
  float origin_x_ = 0.0f, origin_y_ = 0.0f, inv_resolution_ = 1.0f;
  float size_x_f_ = 0.0f, size_y_f_ = 0.0f;
  std::int32_t size_x_ = 0;
  std::int32_t off_map_index_ = 0;
  int footprint_reach_ = 0;  ///< diskReach of the footprint: nearer the edge is a collision
};

}  // namespace terranav
