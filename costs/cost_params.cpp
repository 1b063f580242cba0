#include "terranav/costs/cost_params.hpp"

#include <utility>

#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {

namespace {

void validateTerm(const CostTerm& term, const std::string& source, const std::string& key) {
  TERRANAV_REQUIRE(std::isfinite(term.weight) && term.weight >= 0.0, source, key + ".cost_weight",
                   "must be zero or positive", toText(term.weight));
  TERRANAV_REQUIRE(std::isfinite(term.power) && term.power > 0.0, source, key + ".cost_power",
                   "must be positive", toText(term.power));
}

CostTerm readTerm(const ConfigNode& parent, const std::string& key, CostTerm term) {
  if (!parent.has(key)) return term;
  const ConfigNode node = parent.child(key);
  node.allowOnly({"enabled", "cost_weight", "cost_power"});
  node.read("enabled", term.enabled);
  node.read("cost_weight", term.weight);
  node.read("cost_power", term.power);
  return term;
}

}  // namespace

void CostParams::validate(const std::string& source) const {
  const std::pair<const char*, const CostTerm*> terms[] = {
      {"reference", &reference},
      {"goal", &goal},
      {"goal_angle", &goal_angle},
      {"backward", &backward},
      {"control_effort", &control_effort},
      {"slope_traversability", &slope_traversability},
      {"slope", &slope},
      {"roughness", &roughness}};
  for (const auto& [key, term] : terms) validateTerm(*term, source, key);
  const std::pair<const char*, double> positive[] = {
      {"footprint_radius", footprint_radius_m}, {"slope_crit", slope_crit_rad},
      {"roughness_crit", roughness_crit_m},     {"effort_v_scale", effort_v_scale_mps},
      {"effort_w_scale", effort_w_scale_radps}, {"collision_cost", collision_cost}};
  for (const auto& [key, value] : positive)
    TERRANAV_REQUIRE(std::isfinite(value) && value > 0.0, source, key, "must be positive",
                     toText(value));
  TERRANAV_REQUIRE(std::isfinite(inflation_radius_m) && inflation_radius_m > footprint_radius_m,
                   source, "inflation_radius", "must be larger than footprint_radius",
                   toText(inflation_radius_m));
  TERRANAV_REQUIRE(std::isfinite(goal_angle_threshold_m) && goal_angle_threshold_m >= 0.0, source,
                   "goal_angle_threshold", "must be zero or positive",
                   toText(goal_angle_threshold_m));
}

CostParams readCostParams(const ConfigNode& node, const CostParams& defaults) {
  node.allowOnly({"aggregation",
                  "evaluation",
                  "method",
                  "footprint_radius",
                  "collision_cost",
                  "inflation_radius",
                  "slope_crit",
                  "roughness_crit",
                  "require_clearance",
                  "goal_angle_threshold",
                  "effort_v_scale",
                  "effort_w_scale",
                  "reference",
                  "goal",
                  "goal_angle",
                  "backward",
                  "control_effort",
                  "slope_traversability",
                  "slope",
                  "roughness"});
  CostParams p = defaults;
  if (node.has("aggregation")) {
    const ConfigNode c = node.child("aggregation");
    const std::string s = c.as<std::string>();
    if (s == "sum")
      p.aggregation = Aggregation::kSum;
    else if (s == "max")
      p.aggregation = Aggregation::kMax;
    else
      c.fail("expected sum or max");
  }
  if (node.has("evaluation")) {
    const ConfigNode c = node.child("evaluation");
    const std::string s = c.as<std::string>();
    if (s == "precomputed")
      p.evaluation = TerrainEvaluation::kPrecomputed;
    else if (s == "reference")
      p.evaluation = TerrainEvaluation::kReference;
    else
      c.fail("expected precomputed or reference");
  }
  if (node.has("method")) {
    const ConfigNode c = node.child("method");
    const std::string s = c.as<std::string>();
    if (s == "none")
      p.method = TerrainMethod::kNone;
    else if (s == "slope_traversability")
      p.method = TerrainMethod::kSlopeTraversability;
    else if (s == "slope_roughness")
      p.method = TerrainMethod::kSlopeRoughness;
    else
      c.fail("expected none, slope_traversability or slope_roughness");
  }
  node.read("footprint_radius", p.footprint_radius_m);
  node.read("collision_cost", p.collision_cost);
  node.read("inflation_radius", p.inflation_radius_m);
  node.read("slope_crit", p.slope_crit_rad);
  node.read("roughness_crit", p.roughness_crit_m);
  node.read("require_clearance", p.require_clearance);
  node.read("goal_angle_threshold", p.goal_angle_threshold_m);
  node.read("effort_v_scale", p.effort_v_scale_mps);
  node.read("effort_w_scale", p.effort_w_scale_radps);
  p.reference = readTerm(node, "reference", p.reference);
  p.goal = readTerm(node, "goal", p.goal);
  p.goal_angle = readTerm(node, "goal_angle", p.goal_angle);
  p.backward = readTerm(node, "backward", p.backward);
  p.control_effort = readTerm(node, "control_effort", p.control_effort);
  p.slope_traversability = readTerm(node, "slope_traversability", p.slope_traversability);
  p.slope = readTerm(node, "slope", p.slope);
  p.roughness = readTerm(node, "roughness", p.roughness);
  p.validate(node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return p;
}

const char* toString(Aggregation aggregation) {
  return aggregation == Aggregation::kSum ? "sum" : "max";
}

const char* toString(TerrainMethod method) {
  switch (method) {
    case TerrainMethod::kNone:
      return "none";
    case TerrainMethod::kSlopeTraversability:
      return "slope_traversability";
    case TerrainMethod::kSlopeRoughness:
      return "slope_roughness";
  }
  return "?";
}

const char* toString(TerrainEvaluation evaluation) {
  return evaluation == TerrainEvaluation::kPrecomputed ? "precomputed" : "reference";
}

}  // namespace terranav
