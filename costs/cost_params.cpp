#include "terranav/costs/cost_params.hpp"

#include <ostream>

#include "terranav/core/error.hpp"
#include "terranav/core/param_table.hpp"
#include "terranav/costs/cost_term.hpp"

namespace terranav {

namespace {

const ParamTable<CostParams>& modelTable() {
  static const ParamTable<CostParams> table =
      ParamTable<CostParams>()
          .choice("method", &CostParams::method,
                  {{"none", TerrainMethod::kNone},
                   {"slope_traversability", TerrainMethod::kSlopeTraversability},
                   {"slope_roughness", TerrainMethod::kSlopeRoughness}})
          .choice("aggregation", &CostParams::aggregation,
                  {{"sum", Aggregation::kSum}, {"max", Aggregation::kMax}})
          .choice("evaluation", &CostParams::evaluation,
                  {{"precomputed", TerrainEvaluation::kPrecomputed},
                   {"reference", TerrainEvaluation::kReference}})
          .number("collision_cost", &CostParams::collision_cost, ParamRange::kPositive)
          .flag("require_clearance", &CostParams::require_clearance);
  return table;
}

const ParamTable<CostTerm>& weightTable() {
  static const ParamTable<CostTerm> table =
      ParamTable<CostTerm>()
          .flag("enabled", &CostTerm::enabled)
          .number("cost_weight", &CostTerm::weight, ParamRange::kNonNegative)
          .number("cost_power", &CostTerm::power, ParamRange::kPositive);
  return table;
}

// Written only when not the default, so the files of configurations without it keep their text.
const ParamTable<TermSettings>& unknownTable() {
  static const ParamTable<TermSettings> table =
      ParamTable<TermSettings>().choice("unknown_cells", &TermSettings::unknown_cells,
                                        {{"untraversable", UnknownCells::kUntraversable},
                                         {"collision", UnknownCells::kCollision},
                                         {"traversable", UnknownCells::kTraversable}});
  return table;
}

void readTerm(const ConfigNode& node, TermSettings& term) {
  std::vector<std::string> own;
  for (const TermParamSpec& p : term.spec->params) own.emplace_back(p.key);
  std::vector<std::string> extra = unknownTable().keys();
  extra.insert(extra.end(), own.begin(), own.end());
  weightTable().readStrict(node, term, extra);
  unknownTable().read(node, term);
  for (std::size_t i = 0; i < own.size(); ++i) node.read(own[i], term.values[i]);
  term.source = node.source() + ": " + node.path();
}

std::string numberText(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

double TermSettings::param(const char* key) const {
  for (std::size_t i = 0; i < spec->params.size(); ++i)
    if (std::string(key) == spec->params[i].key) return values[i];
  throwInputError(source, key, "is not a parameter of term " + std::string(spec->name), key);
}

CostParams::CostParams(const CostTermRegistry& registry) {
  for (const TermRegistration& r : registry.terms()) {
    TermSettings t;
    static_cast<CostTerm&>(t) = r.defaults;
    t.spec = &r;
    for (const TermParamSpec& p : r.params) t.values.push_back(p.default_value);
    terms.push_back(std::move(t));
  }
}

CostParams::CostParams() : CostParams(CostTermRegistry::builtin()) {}

TermSettings& CostParams::term(const std::string& name) {
  return const_cast<TermSettings&>(static_cast<const CostParams&>(*this).term(name));
}

const TermSettings& CostParams::term(const std::string& name) const {
  std::string valid;
  for (const TermSettings& t : terms) {
    if (name == t.spec->name) return t;
    valid += std::string(valid.empty() ? "" : ", ") + t.spec->name;
  }
  throwInputError("costs", name, "unknown cost term (valid: " + valid + ")", name);
}

bool CostParams::isActive(const TermSettings& t) const {
  return t.enabled &&
         (t.spec->method == nullptr || std::string(t.spec->method) == toString(method));
}

void CostParams::validate(const std::string& source) const {
  modelTable().validate(*this, source);
  for (const TermSettings& t : terms) {
    const std::string key = t.spec->name;
    weightTable().validate(t, source, key + ".");
    for (std::size_t i = 0; i < t.values.size(); ++i) {
      const char* expected = "";
      TERRANAV_REQUIRE(inParamRange(t.values[i], t.spec->params[i].range, &expected), source,
                       key + "." + t.spec->params[i].key, expected, toText(t.values[i]));
    }
  }
}

CostParams readCostParams(const ConfigNode& node, const CostParams& defaults) {
  CostParams p = defaults;
  std::vector<std::string> term_keys;
  for (const TermSettings& t : p.terms) term_keys.emplace_back(t.spec->name);
  modelTable().readStrict(node, p, term_keys);
  for (TermSettings& t : p.terms)
    if (node.has(t.spec->name)) readTerm(node.child(t.spec->name), t);
  p.validate(node.source() + (node.path().empty() ? "" : ": " + node.path()));
  return p;
}

void writeCostParams(const CostParams& p, std::ostream& out, const std::string& indent) {
  modelTable().write(p, out, indent);
  for (const TermSettings& t : p.terms) {
    out << indent << t.spec->name << ": {" << weightTable().inlineText(t);
    for (std::size_t i = 0; i < t.values.size(); ++i)
      out << ", " << t.spec->params[i].key << ": " << numberText(t.values[i]);
    if (t.unknown_cells != UnknownCells::kUntraversable)
      out << ", " << unknownTable().inlineText(t);
    out << "}\n";
  }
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

const char* toString(UnknownCells unknown_cells) {
  switch (unknown_cells) {
    case UnknownCells::kUntraversable:
      return "untraversable";
    case UnknownCells::kCollision:
      return "collision";
    case UnknownCells::kTraversable:
      return "traversable";
  }
  return "?";
}

}  // namespace terranav
