// Distance of each state to the reference path, averaged over the rollout.

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/exact_math.hpp"
#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {

namespace {

class ReferenceTerm final : public CostTermModel {
 public:
  void accumulate(const StepView& s, float* acc) const override {
    const ReferenceSegments& r = *s.reference;
    // Samples in the inner loop, four at a time. Each sample still sees the same operations in
    // the same order, so the sums are the same to the bit.
    constexpr int kChunk = 64;
    alignas(16) float x[kChunk], y[kChunk], best[kChunk];
    for (int k0 = 0; k0 < s.samples; k0 += kChunk) {
      const int n = std::min(kChunk, s.samples - k0);
      std::fill(std::copy(s.x + k0, s.x + k0 + n, x), x + kChunk, 0.0f);
      std::fill(std::copy(s.y + k0, s.y + k0 + n, y), y + kChunk, 0.0f);
      std::fill(best, best + kChunk, std::numeric_limits<float>::infinity());
      for (int j = 0; j < r.count; ++j) {
        const float ax = r.ax[j], ay = r.ay[j], dx = r.dx[j], dy = r.dy[j], il = r.inv_len2[j];
#if defined(__SSE2__)
        for (int k = 0; k < kChunk; k += 4)
          kernels::minPointSegmentDistance2x4(x + k, y + k, ax, ay, dx, dy, il, best + k);
#else
        for (int k = 0; k < kChunk; ++k)
          best[k] =
              std::min(best[k], kernels::pointSegmentDistance2(x[k], y[k], ax, ay, dx, dy, il));
#endif
      }
      sqrtInPlace(best, n);
      for (int k = 0; k < n; ++k) acc[k0 + k] += best[k];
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
