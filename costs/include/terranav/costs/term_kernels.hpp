#pragma once
// Per-state kernels of the general cost terms, written once and used by both the batch (MPPI)
// and the per-trajectory evaluation.

#include <algorithm>
#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terranav {
namespace kernels {

/// Squared distance from (px, py) to the segment a + s (dx, dy), s in [0, 1]; inv_len2 is
/// 1 / |d|^2 (0 for a degenerate segment).
inline float pointSegmentDistance2(float px, float py, float ax, float ay, float dx, float dy,
                                   float inv_len2) {
  const float rx = px - ax, ry = py - ay;
  // min(max()) rather than std::clamp: the same value for every input, NaN and -0 included,
  // without branches, so loops over samples vectorise.
  const float s = std::min(std::max((rx * dx + ry * dy) * inv_len2, 0.0f), 1.0f);
  const float ex = rx - s * dx, ey = ry - s * dy;
  return ex * ex + ey * ey;
}

#if defined(__SSE2__)
/// best[k] = min(best[k], pointSegmentDistance2(px[k], py[k], ...)) for k < 4: the same
/// operations in the same order, with minps / maxps operands placed so that each lane equals
/// std::min / std::max to the bit, NaN and -0 included.
inline void minPointSegmentDistance2x4(const float* px, const float* py, float ax, float ay,
                                       float dx, float dy, float inv_len2, float* best) {
  const __m128 vdx = _mm_set1_ps(dx), vdy = _mm_set1_ps(dy);
  const __m128 rx = _mm_sub_ps(_mm_loadu_ps(px), _mm_set1_ps(ax));
  const __m128 ry = _mm_sub_ps(_mm_loadu_ps(py), _mm_set1_ps(ay));
  const __m128 along =
      _mm_mul_ps(_mm_add_ps(_mm_mul_ps(rx, vdx), _mm_mul_ps(ry, vdy)), _mm_set1_ps(inv_len2));
  // std::max(a, 0) = (a < 0) ? 0 : a = maxps(0, a); std::min(a, 1) = (1 < a) ? 1 : a = minps(1, a).
  const __m128 s = _mm_min_ps(_mm_set1_ps(1.0f), _mm_max_ps(_mm_setzero_ps(), along));
  const __m128 ex = _mm_sub_ps(rx, _mm_mul_ps(s, vdx)), ey = _mm_sub_ps(ry, _mm_mul_ps(s, vdy));
  const __m128 d2 = _mm_add_ps(_mm_mul_ps(ex, ex), _mm_mul_ps(ey, ey));
  // std::min(b, d) = (d < b) ? d : b = minps(d, b).
  _mm_storeu_ps(best, _mm_min_ps(d2, _mm_loadu_ps(best)));
}
#endif

/// Backward motion distance of one step: max(0, -v) dt.
inline float backwardDistance(float v, float dt) { return v < 0.0f ? -v * dt : 0.0f; }

#if defined(__SSE2__)
/// backwardDistance of v[0..3], lane for lane the same bits.
inline __m128 backwardDistancex4(const float* v, float dt) {
  const __m128 x = _mm_loadu_ps(v);
  const __m128 negated = _mm_xor_ps(x, _mm_set1_ps(-0.0f));
  return _mm_and_ps(_mm_cmplt_ps(x, _mm_setzero_ps()), _mm_mul_ps(negated, _mm_set1_ps(dt)));
}
#endif

/// Control effort of one step: (v / sv)^2 + (w / sw)^2.
inline float controlEffort(float v, float w, float inv_sv, float inv_sw) {
  const float a = v * inv_sv, b = w * inv_sw;
  return a * a + b * b;
}

/// |wrap(a - b)| in [0, pi].
inline float angleDistance(float a, float b) {
  return static_cast<float>(std::fabs(std::remainder(static_cast<double>(a) - b, 2.0 * M_PI)));
}

}  // namespace kernels
}  // namespace terranav
