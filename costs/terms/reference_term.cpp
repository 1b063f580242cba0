// Distance of each state to the reference path, averaged over the rollout.

#include <algorithm>
#include <cmath>
#include <limits>

#include "terranav/core/exact_math.hpp"
#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/term_kernels.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terranav {

namespace {

/// best[k] = min(best[k], squared distance of (x[k], y[k]) to segment j) for k < kChunk.
template <int kChunk>
void minDistanceToSegment(const ReferenceSegments& r, int j, const float* x, const float* y,
                          float* best) {
  const float ax = r.ax[j], ay = r.ay[j], dx = r.dx[j], dy = r.dy[j], il = r.inv_len2[j];
#if defined(__SSE2__)
  for (int k = 0; k < kChunk; k += 4)
    kernels::minPointSegmentDistance2x4(x + k, y + k, ax, ay, dx, dy, il, best + k);
#else
  for (int k = 0; k < kChunk; ++k)
    best[k] = std::min(best[k], kernels::pointSegmentDistance2(x[k], y[k], ax, ay, dx, dy, il));
#endif
}

/// Axis-aligned bounds of a set of points or of a segment, in double.
struct Box {
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  /// Largest coordinate magnitude (scales the rounding error of distances near the box).
  double magnitude() const {
    return std::max({std::fabs(x0), std::fabs(x1), std::fabs(y0), std::fabs(y1)});
  }
};

/// Squared distance between two boxes: a lower bound for any two points inside them.
double gap2(const Box& a, const Box& b) {
  const double gx = std::max({0.0, b.x0 - a.x1, a.x0 - b.x1});
  const double gy = std::max({0.0, b.y0 - a.y1, a.y0 - b.y1});
  return gx * gx + gy * gy;
}

Box segmentBox(const ReferenceSegments& r, int j) {
  const double ax = r.ax[j], ay = r.ay[j], bx = ax + r.dx[j], by = ay + r.dy[j];
  return {std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)};
}

/// Bounds of the kChunk points; false if one is NaN.
template <int kChunk>
bool pointBox(const float* x, const float* y, Box& box) {
#if defined(__SSE2__)
  __m128 x0 = _mm_loadu_ps(x), x1 = x0, y0 = _mm_loadu_ps(y), y1 = y0;
  __m128 nan = _mm_or_ps(_mm_cmpunord_ps(x0, x0), _mm_cmpunord_ps(y0, y0));
  for (int k = 4; k < kChunk; k += 4) {
    const __m128 px = _mm_loadu_ps(x + k), py = _mm_loadu_ps(y + k);
    nan = _mm_or_ps(nan, _mm_or_ps(_mm_cmpunord_ps(px, px), _mm_cmpunord_ps(py, py)));
    x0 = _mm_min_ps(x0, px), x1 = _mm_max_ps(x1, px);
    y0 = _mm_min_ps(y0, py), y1 = _mm_max_ps(y1, py);
  }
  if (_mm_movemask_ps(nan) != 0) return false;
  alignas(16) float v[4][4];
  _mm_store_ps(v[0], x0), _mm_store_ps(v[1], y0), _mm_store_ps(v[2], x1), _mm_store_ps(v[3], y1);
  box = {*std::min_element(v[0], v[0] + 4), *std::min_element(v[1], v[1] + 4),
         *std::max_element(v[2], v[2] + 4), *std::max_element(v[3], v[3] + 4)};
  return true;
#else
  float x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
  for (int k = 0; k < kChunk; ++k) {
    if (!(x[k] == x[k] && y[k] == y[k])) return false;
    x0 = std::min(x0, x[k]), x1 = std::max(x1, x[k]);
    y0 = std::min(y0, y[k]), y1 = std::max(y1, y[k]);
  }
  box = {x0, y0, x1, y1};
  return true;
#endif
}

/// The largest of kChunk non-NaN values.
template <int kChunk>
float largest(const float* v) {
#if defined(__SSE2__)
  __m128 m = _mm_loadu_ps(v);
  for (int k = 4; k < kChunk; k += 4) m = _mm_max_ps(m, _mm_loadu_ps(v + k));
  alignas(16) float lanes[4];
  _mm_store_ps(lanes, m);
  return *std::max_element(lanes, lanes + 4);
#else
  return *std::max_element(v, v + kChunk);
#endif
}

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
      // A short last chunk repeats its first state (which bounds nothing new).
      std::fill(std::copy(s.x + k0, s.x + k0 + n, x), x + kChunk, s.x[k0]);
      std::fill(std::copy(s.y + k0, s.y + k0 + n, y), y + kChunk, s.y[k0]);
      std::fill(best, best + kChunk, std::numeric_limits<float>::infinity());
      if (r.count <= 2) {
        for (int j = 0; j < r.count; ++j) minDistanceToSegment<kChunk>(r, j, x, y, best);
      } else {
        minOverNearSegments<kChunk>(r, x, y, best);
      }
      sqrtInPlace(best, n);
      for (int k = 0; k < n; ++k) acc[k0 + k] += best[k];
    }
  }
  double finish(float acc, const TrajectoryEnd& end) const override {
    return acc * (1.0 / std::max(1, end.steps));
  }

 private:
  /// The minimum over all segments, skipping those that cannot hold it: the segment nearest the
  /// points' bounding box goes first, and a segment whose box lies further from the points' box
  /// than the largest distance found so far, plus a bound on float rounding, cannot lower any
  /// sample's minimum. A minimum does not depend on the order of its operands, so the result
  /// is the same to the bit as taking every segment.
  template <int kChunk>
  static void minOverNearSegments(const ReferenceSegments& r, const float* x, const float* y,
                                  float* best) {
    Box points;
    if (!pointBox<kChunk>(x, y, points)) {  // NaN states: nothing to bound
      for (int j = 0; j < r.count; ++j) minDistanceToSegment<kChunk>(r, j, x, y, best);
      return;
    }
    // Each segment's gap to the points, kept for the second pass when there are few.
    constexpr int kKept = 64;
    double kept_gap2[kKept];
    int first = 0;
    double first_gap2 = INFINITY, segments_magnitude = 0.0;
    for (int j = 0; j < r.count; ++j) {
      const Box b = segmentBox(r, j);
      segments_magnitude = std::max(segments_magnitude, b.magnitude());
      const double g2 = gap2(points, b);
      if (j < kKept) kept_gap2[j] = g2;
      if (g2 < first_gap2) first_gap2 = g2, first = j;
    }
    minDistanceToSegment<kChunk>(r, first, x, y, best);
    // The float kernel's distance is within a few units of rounding of the coordinates'
    // magnitude of the true one; 64 of them is far more than enough. Infinite coordinates make
    // the bound infinite, so nothing is skipped.
    const double rounding = 64.0 * 0x1.0p-24 * (points.magnitude() + segments_magnitude);
    const double reach = std::sqrt(static_cast<double>(largest<kChunk>(best))) + rounding;
    const double reach2 = reach * reach;
    for (int j = 0; j < r.count; ++j) {
      const double g2 = j < kKept ? kept_gap2[j] : gap2(points, segmentBox(r, j));
      if (j != first && !(g2 > reach2)) minDistanceToSegment<kChunk>(r, j, x, y, best);
    }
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
