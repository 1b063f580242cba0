// Distance of each state to the reference path, averaged over the rollout.

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

class ReferenceTerm final : public CostTermModel {
 public:
  void accumulate(const StepView& s, float* acc) const override {
    const ReferenceSegments& r = *s.reference;
    for (int k = 0; k < s.samples; ++k) {
      float best = std::numeric_limits<float>::infinity();
      for (int j = 0; j < r.count; ++j)
        best = std::min(best, kernels::pointSegmentDistance2(s.x[k], s.y[k], r.ax[j], r.ay[j],
                                                             r.dx[j], r.dy[j], r.inv_len2[j]));
      acc[k] += std::sqrt(best);
    }
  }
  double finish(float acc, const TrajectoryEnd& end) const override {
    return acc * (1.0 / std::max(1, end.steps));
  }
};

}  // namespace

TermRegistration referenceTerm() {
  return {"reference",
          nullptr,
          {true, 2.0, 1.0},
          {},
          [](const TermSettings&, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<ReferenceTerm>();
          },
          "mean distance of the states to the reference path (m)"};
}

}  // namespace terranav
