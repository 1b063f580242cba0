#pragma once
// Sine and cosine of a float array in one pass, bit for bit what Eigen's `.sin()` and `.cos()`
// array expressions give. Eigen's packet sine and cosine (EIGEN_FAST_MATH) share their range
// reduction and both polynomials and differ only in the final select and sign, so one pass makes
// both for little more than the price of one. Every seeded result in terranav was computed with
// Eigen's expressions, so the fused pass reproduces them exactly rather than approximately:
// - the packet kernel performs Eigen 3.4's operations in Eigen's order (tests/core check this
//   against Eigen on every float class: zero, signs, quadrant edges, huge, inf, NaN);
// - Eigen's assignment loop computes some elements one at a time with std::sin / std::cos (those
//   before the destination's first 16-byte boundary and after its last whole packet), so the
//   caller names the destination each result would have been assigned to.
// Builds where Eigen uses other packets (AVX, FMA, no SSE2) fall back to Eigen's own expressions.

#include <cstddef>

namespace terranav {

/// The elements of an n-float Eigen assignment to `dst` that Eigen evaluates as packets:
/// [begin, end); the rest it evaluates one scalar at a time.
struct EigenPacketSpan {
  std::ptrdiff_t begin = 0, end = 0;
  bool contains(std::ptrdiff_t i) const { return i >= begin && i < end; }
};
EigenPacketSpan eigenPacketSpan(const float* dst, std::ptrdiff_t n);

/// s[i] = sin(x[i]) and c[i] = cos(x[i]) for i < n, with the bits Eigen's `.sin()` gives when
/// assigned over `s_span` and `.cos()` over `c_span` (see eigenPacketSpan). `s` or `c` may be `x`
/// itself; `s` and `c` must not overlap.
void sinCosLikeEigen(const float* x, std::ptrdiff_t n, float* s, EigenPacketSpan s_span, float* c,
                     EigenPacketSpan c_span);

}  // namespace terranav
