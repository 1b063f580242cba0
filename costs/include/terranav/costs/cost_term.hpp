#pragma once
// Cost terms as modules (paper, "Path Following": S(pi) = sum_i alpha_i S_i(pi)^beta_i). Each
// term lives in one file under costs/terms/ and registers itself with one line in
// costs/terms/registry.cpp: its name, its defaults, its own parameters and a factory for its
// evaluator. The evaluator adds one time step of all samples at a time (the inner loop runs
// inside the term, so the virtual call is per term and step, never per state) and turns its
// accumulator into S_i. Terrain terms also give a per-cell value and collision rule, which the
// terrain cost model packs into one table read once per state. costs/README.md shows how to add
// a term.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/costs/cost_params.hpp"

namespace terranav {

/// Reference polyline as segments a + s d, s in [0, 1] (inv_len2 = 1 / |d|^2, 0 if degenerate).
struct ReferenceSegments {
  const float *ax = nullptr, *ay = nullptr, *dx = nullptr, *dy = nullptr, *inv_len2 = nullptr;
  int count = 0;
};

/// One time step of a rollout batch: per-sample columns (contiguous over the samples).
struct StepView {
  int samples = 0;
  float dt = 0.1f;
  Aggregation aggregation = Aggregation::kMax;
  const float *x = nullptr, *y = nullptr, *yaw = nullptr, *v = nullptr, *w = nullptr;
  /// Terrain table row of each sample's state: rows[k][slot] is a terrain term's value.
  const float* const* rows = nullptr;
  const ReferenceSegments* reference = nullptr;
};

/// What a trajectory ended at, for terms of the final state and for averages.
struct TrajectoryEnd {
  int steps = 0;
  float x = 0.0f, y = 0.0f, yaw = 0.0f;  ///< last state
  Pose2 goal;
};

/// Terrain values of one state: from the analysis layers or from the literal formulas.
struct TerrainInputs {
  float slope_rad = 0.0f;    ///< footprint plane-fit slope (NaN if unknown)
  float roughness_m = 0.0f;  ///< footprint plane-fit RMS residual (NaN if unknown)
  float clearance_m = 0.0f;  ///< distance to the nearest untraversable cell centre
  /// Largest height difference of two neighbouring known cells in the footprint (NaN if there
  /// is no such pair)
  float neighbour_step_m = 0.0f;
  float height_std_m = 0.0f;  ///< largest sqrt(variance) over the footprint (NaN if none known)
};

/// Which terrain inputs a term reads (the reference mode computes only these; the optional
/// analysis layers are computed only when a term needs them).
enum TerrainNeed : unsigned {
  kNeedsNothing = 0,
  kNeedsPlaneFit = 1,
  kNeedsClearance = 2,
  kNeedsNeighbourStep = 4,
  kNeedsHeightStd = 8,
  /// The known-only layers (set by the cost model for a term whose unknown_cells is not
  /// untraversable, never by a term's needs()).
  kNeedsKnownOnly = 16,
};

/// Robot values every term may use (from RobotParams, through CostParams).
struct TermContext {
  double footprint_radius_m = 0.3;
  double slope_crit_rad = 0.2;
  double roughness_crit_m = 0.01;
  double half_track_m = 0.10;        ///< half the wheel track (support rectangle, across)
  double half_wheel_base_m = 0.055;  ///< half the wheel base (support rectangle, along)
  double com_height_m = 0.06;        ///< centre of mass above the support plane
};

/// The context of the terms from a CostParams' robot values.
TermContext termContext(const CostParams& params);

/// The evaluator of one enabled term (immutable; built by the term's factory).
class CostTermModel {
 public:
  virtual ~CostTermModel() = default;
  /// Adds this step's per-state values of every sample into acc[0 .. samples).
  virtual void accumulate(const StepView& step, float* acc) const = 0;
  /// S_i of one trajectory from its accumulator (before alpha S^beta).
  virtual double finish(float acc, const TrajectoryEnd& end) const = 0;

  /// True for terms read from the terrain table (the methods below then apply).
  virtual bool isTerrain() const { return false; }
  /// Per-state terrain value; NaN makes the state unknown (a collision).
  virtual float cellValue(const TerrainInputs& /*in*/) const { return 0.0f; }
  /// True when the state is a collision for this term.
  virtual bool cellCollision(const TerrainInputs& /*in*/) const { return false; }
  /// Value stored for states off the map (which are collisions anyway).
  virtual float offMapValue() const { return 0.0f; }
  /// Inputs cellValue and cellCollision read (TerrainNeed bits).
  virtual unsigned needs() const { return kNeedsNothing; }

  /// Table slot of a terrain term (set by the terrain cost model).
  int slot = -1;
};

/// A term's own numeric parameter (besides enabled, cost_weight and cost_power).
struct TermParamSpec {
  const char* key;
  double default_value;
  ParamRange range;
  const char* doc;
};

/// Everything the registry knows of a term.
struct TermRegistration {
  const char* name;    ///< YAML key under costs:
  const char* method;  ///< terrain method the term belongs to, or nullptr (active when enabled)
  CostTerm defaults;
  std::vector<TermParamSpec> params;
  /// Builds the evaluator; throws InputError naming settings.source for impossible values.
  std::unique_ptr<CostTermModel> (*make)(const TermSettings& settings, const TermContext& context);
  const char* doc;
};

/// The list of known terms. builtin() holds the shipped ones; a copy can add more (tests, a
/// study's experimental term) and is passed to CostParams explicitly.
class CostTermRegistry {
 public:
  explicit CostTermRegistry(std::vector<TermRegistration> terms) : terms_(std::move(terms)) {}
  /// The shipped terms, in evaluation order (the order also fixes the sum's rounding).
  static const CostTermRegistry& builtin();
  const std::vector<TermRegistration>& terms() const { return terms_; }
  /// Appends a term; throws InputError if the name is taken.
  void add(TermRegistration term);

 private:
  std::vector<TermRegistration> terms_;
};

/// Accumulates the aggregated value of a terrain slot: sum or max over the steps.
void aggregateTerrainSlot(const StepView& step, int slot, float* acc);

/// Base of terrain terms: accumulation by aggregation of the table slot, S_i = the aggregate.
class TerrainTermModel : public CostTermModel {
 public:
  void accumulate(const StepView& step, float* acc) const override {
    aggregateTerrainSlot(step, slot, acc);
  }
  double finish(float acc, const TrajectoryEnd& /*end*/) const override { return acc; }
  bool isTerrain() const override { return true; }
};

}  // namespace terranav
