#pragma once
// Shared by the footprint-maximum terrain terms (step, variance): the per-state value is one
// TerrainInputs field; NaN (nothing known in the footprint) is a collision, and with a critical
// value > 0 so is a state whose value exceeds it (compared in double); 0 makes it a cost only.

#include <memory>

#include "terranav/costs/cost_term.hpp"

namespace terranav {

/// A terrain term reading one input field, with an optional critical value.
class CriticalValueTerm final : public TerrainTermModel {
 public:
  CriticalValueTerm(float TerrainInputs::*field, unsigned need, double critical)
      : field_(field), need_(need), critical_(critical) {}
  float cellValue(const TerrainInputs& in) const override { return in.*field_; }
  bool cellCollision(const TerrainInputs& in) const override {
    const double v = in.*field_;
    return !(v == v) || (critical_ > 0.0 && v > critical_);
  }
  unsigned needs() const override { return need_; }

 private:
  float TerrainInputs::*field_;
  unsigned need_;
  double critical_;
};

/// The `critical_m` parameter of such a term (default 0: no collision).
inline TermParamSpec criticalParam(const char* doc) {
  return {"critical_m", 0.0, ParamRange::kNonNegative, doc};
}

}  // namespace terranav
