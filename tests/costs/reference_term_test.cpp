// The reference term skips path segments that cannot be nearest to a state; the sums must stay
// those of taking every segment, to the bit, whatever the path, the spread of the states, the
// coordinates' magnitude or NaN states.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../support/float_bits.hpp"

#include "terranav/core/random.hpp"
#include "terranav/costs/cost_params.hpp"
#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

namespace terranav {
namespace {

std::unique_ptr<CostTermModel> referenceModel() {
  for (const TermRegistration& t : CostTermRegistry::builtin().terms())
    if (std::string(t.name) == "reference") {
      TermSettings settings;
      settings.spec = &t;
      return t.make(settings, TermContext{});
    }
  ADD_FAILURE() << "no reference term";
  return nullptr;
}

struct Polyline {
  std::vector<float> ax, ay, dx, dy, inv_len2;
  ReferenceSegments view() const {
    return {ax.data(), ay.data(),       dx.data(),
            dy.data(), inv_len2.data(), static_cast<int>(ax.size())};
  }
};

/// A wandering path of `points` vertices from (x0, y0), steps of up to `step` m.
Polyline randomPath(RandomEngine& rng, int points, double x0, double y0, double step) {
  Polyline p;
  double x = x0, y = y0, heading = 2.0 * M_PI * rng.uniform();
  for (int i = 0; i + 1 < points; ++i) {
    heading += rng.uniform() - 0.5;
    const double len = step * rng.uniform() * (i % 7 == 3 ? 0.0 : 1.0);  // some degenerate
    const double nx = x + len * std::cos(heading), ny = y + len * std::sin(heading);
    const float dx = static_cast<float>(nx - x), dy = static_cast<float>(ny - y);
    const float len2 = dx * dx + dy * dy;
    p.ax.push_back(static_cast<float>(x));
    p.ay.push_back(static_cast<float>(y));
    p.dx.push_back(dx);
    p.dy.push_back(dy);
    p.inv_len2.push_back(len2 > 0.0f ? 1.0f / len2 : 0.0f);
    x = nx, y = ny;
  }
  return p;
}

TEST(ReferenceTerm, SkippingFarSegmentsGivesTheSumsOfTakingEverySegment) {
  const std::unique_ptr<CostTermModel> model = referenceModel();
  ASSERT_TRUE(model);
  RandomEngine rng(17);
  int cases = 0;
  for (const double offset : {0.0, 1e3, 2e5})
    for (const int points : {2, 3, 4, 12, 61})
      for (const double spread : {0.02, 0.5, 3.0, 40.0})
        for (int repeat = 0; repeat < 4; ++repeat) {
          const Polyline path = randomPath(rng, points, offset, -offset, 0.4);
          const ReferenceSegments segments = path.view();
          const int samples = 1 + static_cast<int>(rng() % 300);
          std::vector<float> x(static_cast<std::size_t>(samples)), y(x.size());
          const double cx = offset + 1.5 * (rng.uniform() - 0.5);
          const double cy = -offset + 1.5 * (rng.uniform() - 0.5);
          for (std::size_t k = 0; k < x.size(); ++k) {
            x[k] = static_cast<float>(cx + spread * (rng.uniform() - 0.5));
            y[k] = static_cast<float>(cy + spread * (rng.uniform() - 0.5));
          }
          if (repeat == 3) x[x.size() / 2] = std::numeric_limits<float>::quiet_NaN();
          StepView step;
          step.samples = samples;
          step.x = x.data();
          step.y = y.data();
          step.reference = &segments;
          std::vector<float> acc(x.size(), 0.25f);
          model->accumulate(step, acc.data());
          for (std::size_t k = 0; k < x.size(); ++k) {
            float best = std::numeric_limits<float>::infinity();
            for (int j = 0; j < segments.count; ++j)
              best = std::min(best, kernels::pointSegmentDistance2(
                                        x[k], y[k], segments.ax[j], segments.ay[j], segments.dx[j],
                                        segments.dy[j], segments.inv_len2[j]));
            const float expected = 0.25f + std::sqrt(best);
            ASSERT_EQ(floatBits(acc[k]), floatBits(expected))
                << "sample " << k << " of " << samples << ", " << points << " points, spread "
                << spread << ", offset " << offset << ": " << acc[k] << " vs " << expected;
          }
          ++cases;
        }
  EXPECT_EQ(cases, 240);
}

}  // namespace
}  // namespace terranav
