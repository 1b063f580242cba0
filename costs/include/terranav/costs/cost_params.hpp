#pragma once
// Parameters of every cost term (paper, "Path Following"): S(pi) = sum_i alpha_i S_i(pi)^beta_i,
// each term with `enabled`, `weight` (alpha) and `power` (beta). One struct, one strict YAML
// reader (readCostParams), one validate().

#include <cmath>
#include <string>

namespace terranav {

class ConfigNode;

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

/// Which terrain cost function is active (the paper's two proposals, or none).
enum class TerrainMethod { kNone, kSlopeTraversability, kSlopeRoughness };

/// One term of S(pi): alpha * S_i^beta when enabled.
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

/// Every cost term with its parameters. Defaults: the authors' Slope-Roughness parameter set
/// (authors-experiments/data/config_slp_rgh.xml).
struct CostParams {
  /// Distance of each state to the reference path, averaged over the rollout.
  CostTerm reference{true, 2.0, 1.0};
  /// Distance of the rollout's last state to the goal.
  CostTerm goal{true, 30.0, 1.0};
  /// |yaw - goal yaw| of the last state, only when that state is within goal_angle_threshold_m.
  CostTerm goal_angle{true, 1.0, 1.0};
  double goal_angle_threshold_m = 0.2;
  /// Backward motion distance: sum of max(0, -v) dt.
  CostTerm backward{true, 50.0, 1.0};
  /// Control effort: mean of (v / v_scale)^2 + (w / w_scale)^2 over the rollout.
  CostTerm control_effort{false, 1.0, 1.0};
  double effort_v_scale_mps = 0.5;
  double effort_w_scale_radps = 1.3;

  /// Active terrain cost function.
  TerrainMethod method = TerrainMethod::kSlopeRoughness;
  /// Slope-Traversability: per state (r/d - r/R) / (1 - r/R) for r <= d < R (inversely
  /// proportional to the distance d to the nearest untraversable cell), 0 beyond R; d < r is a
  /// collision (r = footprint radius, R = inflation radius).
  CostTerm slope_traversability{true, 20.0, 1.0};
  double inflation_radius_m = 0.75;
  /// Slope-Roughness: slope (rad) and roughness (m) of the footprint plane fit per state; a
  /// state over either critical value is a collision.
  CostTerm slope{true, 10.0, 1.0};
  CostTerm roughness{true, 1000.0, 1.0};
  double slope_crit_rad = 0.2;
  double roughness_crit_m = 0.01;
  /// Slope-Roughness only: also count a state whose clearance to the nearest untraversable
  /// cell is below the footprint radius as a collision (the plane fit alone averages a steep
  /// edge at the rim of the disk away).
  bool require_clearance = false;

  double footprint_radius_m = 0.3;
  Aggregation aggregation = Aggregation::kMax;
  TerrainEvaluation evaluation = TerrainEvaluation::kPrecomputed;
  /// Added once to a trajectory with at least one collision state (unknown or off-map cells
  /// count as collisions).
  double collision_cost = 1.0e6;

  /// Throws InputError naming source and key for impossible values.
  void validate(const std::string& source = "costs") const;
};

/// Reads a `costs:` mapping strictly (unknown keys are errors listing the valid ones). Keys:
/// aggregation (sum|max), evaluation (precomputed|reference), method (none|slope_traversability|
/// slope_roughness), footprint_radius, collision_cost, inflation_radius, slope_crit,
/// roughness_crit, require_clearance, goal_angle_threshold, effort_v_scale, effort_w_scale, and
/// one mapping
/// {enabled, cost_weight, cost_power} per term: reference, goal, goal_angle, backward,
/// control_effort, slope_traversability, slope, roughness. Missing keys keep `defaults`.
CostParams readCostParams(const ConfigNode& node, const CostParams& defaults = {});

/// Name used in YAML and tables for an aggregation / method.
const char* toString(Aggregation aggregation);
const char* toString(TerrainMethod method);
const char* toString(TerrainEvaluation evaluation);

}  // namespace terranav
