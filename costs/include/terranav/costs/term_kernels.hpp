#pragma once
// Per-state kernels of the general cost terms, written once and used by both the batch (MPPI)
// and the per-trajectory evaluation.

#include <algorithm>
#include <cmath>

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

/// Backward motion distance of one step: max(0, -v) dt.
inline float backwardDistance(float v, float dt) { return v < 0.0f ? -v * dt : 0.0f; }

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
