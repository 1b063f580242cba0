// Backward motion distance: sum of max(0, -v) dt.

#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

class BackwardTerm final : public CostTermModel {
 public:
  void accumulate(const StepView& s, float* acc) const override {
    int k = 0;
#if defined(__SSE2__)
    for (; k + 4 <= s.samples; k += 4)
      _mm_storeu_ps(acc + k,
                    _mm_add_ps(_mm_loadu_ps(acc + k), kernels::backwardDistancex4(s.v + k, s.dt)));
#endif
    for (; k < s.samples; ++k) acc[k] += kernels::backwardDistance(s.v[k], s.dt);
  }
  double finish(float acc, const TrajectoryEnd&) const override { return acc; }
};

}  // namespace

TermRegistration backwardTerm() {
  return {"backward",
          nullptr,
          {true, 50.0, 1.0},
          {},
          [](const TermSettings&, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<BackwardTerm>();
          },
          "distance driven backwards (m)"};
}

}  // namespace terranav
