// The built-in cost terms (term_list.inc) and the terrain-slot accumulation they share.

#include <algorithm>

#include "terranav/core/error.hpp"
#include "terranav/costs/cost_term.hpp"

namespace terranav {

#define TERRANAV_COST_TERM(factory) TermRegistration factory();
#include "term_list.inc"
#undef TERRANAV_COST_TERM

const CostTermRegistry& CostTermRegistry::builtin() {
#define TERRANAV_COST_TERM(factory) factory(),
  static const CostTermRegistry registry({
#include "term_list.inc"
  });
#undef TERRANAV_COST_TERM
  return registry;
}

void CostTermRegistry::add(TermRegistration term) {
  for (const TermRegistration& t : terms_)
    TERRANAV_REQUIRE(std::string(t.name) != term.name, "cost term registry", term.name,
                     "is registered twice", term.name);
  terms_.push_back(std::move(term));
}

void aggregateTerrainSlot(const StepView& step, int slot, float* acc) {
  const float* const* rows = step.rows;
  if (step.aggregation == Aggregation::kSum) {
    for (int k = 0; k < step.samples; ++k) acc[k] += rows[k][slot];
  } else {
    for (int k = 0; k < step.samples; ++k) acc[k] = std::max(acc[k], rows[k][slot]);
  }
}

}  // namespace terranav
