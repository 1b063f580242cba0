#pragma once
// Eigen's vectorised sine, cosine and logarithm over float arrays, faster and bit for bit what
// Eigen's `.sin()`, `.cos()` and `.log()` array expressions give. Every seeded result in terranav
// (the MPPI noise and rollouts) was computed with those expressions, so these reproduce them
// exactly rather than approximately:
// - sine and cosine come from one pass: Eigen's packet kernels share their range reduction and
//   both polynomials and differ only in the final select and sign;
// - the logarithm skips the handling of zero, negative, denormal and non-finite inputs for the
//   packets that have none (those go to Eigen's own kernel);
// - the packet kernels perform Eigen 3.4's operations in Eigen's order (tests/core compares
//   them with Eigen on every float class, and the logarithm on every Box-Muller input);
// - Eigen's assignment loop computes some elements one at a time with std::sin, std::cos or
//   std::log (those before the destination's first 16-byte boundary and after its last whole
//   packet), so the caller names the destination each result would have been assigned to.
// - on CPUs with AVX2 the packets go eight at a time (the same operations, no FMA, so the same
//   bits: tests run both widths).
// Builds where Eigen uses other packets (AVX, FMA, no SSE2) fall back to Eigen's expressions.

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

/// out[i] = log(x[i]) for i < n, with the bits of Eigen's `.log()` assigned over `span`. `out`
/// may be `x`.
void logLikeEigen(const float* x, std::ptrdiff_t n, float* out, EigenPacketSpan span);

/// Lets the kernels use AVX2 where the CPU has it (the default) or not; returns the previous
/// setting. For tests and comparisons: both give the same bits.
bool useAvx2PacketMath(bool enabled);

}  // namespace terranav
