#pragma once
// Parameters of the trajectory cost S(pi) = sum_i alpha_i S_i(pi)^beta_i (paper, "Path
// Following"): the model-level options, the robot values the terms read, and one TermSettings
// per registered term (costs/terms/), each with `enabled`, `weight` (alpha), `power` (beta) and
// its own parameters. One strict YAML reader (readCostParams) and one writer (writeCostParams),
// both driven by the term registry, so a term's key is spelled once, in its own file.

#include <cmath>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/param_range.hpp"

namespace terranav {

class ConfigNode;
class CostTermRegistry;
struct TermRegistration;

/// How per-state terrain values are combined along a trajectory.
enum class Aggregation {
  kSum,  ///< the paper's formulas: S = sum_i s_i
  kMax,  ///< the authors' code: S = max_i s_i, with critical thresholds as collisions
};

/// Where per-state terrain values come from.
enum class TerrainEvaluation {
  kPrecomputed,  ///< one nearest-cell lookup in the precomputed analysis layers
  kReference,    ///< the paper's literal per-point plane fit and nearest-cell search
};

/// Which of the paper's terrain cost functions is active; terms registered with a method are
/// active only under it.
enum class TerrainMethod { kNone, kSlopeTraversability, kSlopeRoughness };

/// How a terrain term reads the map's unknown cells (costs.<term>.unknown_cells). The
/// analysis layers count them as untraversable: a clearance stops at them, a plane fit whose
/// disk holds one is NaN; the known-only layers (TerrainLayers::known_only) count them as
/// traversable. A state on an unknown cell is a collision whatever the choice.
enum class UnknownCells {
  kUntraversable,  ///< value and collision from the analysis layers
  kCollision,      ///< collision from either, value from the known-only layers
  kTraversable,    ///< value and collision from the known-only layers
};

/// alpha * S^beta when enabled.
struct CostTerm {
  bool enabled = true;
  double weight = 1.0;  ///< alpha_i
  double power = 1.0;   ///< beta_i
  /// alpha * value^beta (0 when disabled); value is clamped at 0 first.
  double apply(double value) const {
    if (!enabled) return 0.0;
    value = value > 0.0 ? value : 0.0;
    return weight * (power == 1.0 ? value : std::pow(value, power));
  }
};

/// One registered term's settings.
struct TermSettings : CostTerm {
  const TermRegistration* spec = nullptr;
  std::vector<double> values;  ///< the term's own parameters, in spec->params order
  UnknownCells unknown_cells = UnknownCells::kUntraversable;  ///< terrain terms only
  std::string source = "costs";  ///< where the settings were read, for messages
  /// A parameter by key; throws InputError for an unknown key.
  double param(const char* key) const;
};

/// Model-level options and every term's settings. Defaults: the authors' Slope-Roughness
/// parameter set (authors-experiments/data/config_slp_rgh.xml).
struct CostParams {
  /// Default settings of every term of `registry`.
  explicit CostParams(const CostTermRegistry& registry);
  CostParams();  ///< the built-in registry

  TerrainMethod method = TerrainMethod::kSlopeRoughness;
  Aggregation aggregation = Aggregation::kMax;
  TerrainEvaluation evaluation = TerrainEvaluation::kPrecomputed;
  /// Added once to a trajectory with at least one collision state (unknown or off-map cells
  /// count as collisions).
  double collision_cost = 1.0e6;
  /// Slope-Roughness only: also count a state whose clearance to the nearest untraversable
  /// cell is below the footprint radius as a collision (the plane fit alone averages a steep
  /// edge at the rim of the disk away).
  bool require_clearance = false;

  /// Robot values (RobotParams: footprint_radius_m, max_slope_rad, max_roughness_m, half of
  /// track_width_m and wheel_base_m, com_height_m); set from the robot by the terrain setup,
  /// never read from a cost file.
  double footprint_radius_m = 0.3;
  double slope_crit_rad = 0.2;
  double roughness_crit_m = 0.01;
  double half_track_m = 0.10;
  double half_wheel_base_m = 0.055;
  double com_height_m = 0.06;

  /// One entry per registered term, in registry order.
  std::vector<TermSettings> terms;

  /// A term by name; throws InputError listing the names for an unknown one.
  TermSettings& term(const std::string& name);
  const TermSettings& term(const std::string& name) const;
  /// True when the term takes part: enabled, and general or of the active method.
  bool isActive(const TermSettings& term) const;

  /// Throws InputError naming source and key for impossible values.
  void validate(const std::string& source = "costs") const;
};

/// Reads a `costs:` mapping strictly (unknown keys are errors listing the valid ones): method
/// (none|slope_traversability|slope_roughness), aggregation (sum|max), evaluation
/// (precomputed|reference), collision_cost, require_clearance, and per term a mapping
/// {enabled, cost_weight, cost_power, unknown_cells (untraversable|collision|traversable),
/// <its parameters>}. Missing keys keep `defaults`.
CostParams readCostParams(const ConfigNode& node, const CostParams& defaults = CostParams());
/// The `costs:` mapping in the layout readCostParams reads, each line prefixed by `indent`.
void writeCostParams(const CostParams& params, std::ostream& out, const std::string& indent);

/// Name used in YAML and tables for an aggregation / method / evaluation.
const char* toString(Aggregation aggregation);
const char* toString(TerrainMethod method);
const char* toString(TerrainEvaluation evaluation);
const char* toString(UnknownCells unknown_cells);

}  // namespace terranav
