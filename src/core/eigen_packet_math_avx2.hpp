#pragma once
// The packet kernels (packet_kernels.hpp) eight lanes wide: the same operations (no FMA), so
// every lane has the bits of Eigen's SSE kernels. Built with -mavx2 in a translation unit of
// their own (raw intrinsics and the kernel templates only, nothing else shared with the
// library) and called only when the CPU has AVX2.

#include <cstddef>

namespace terranav {
namespace avx2 {

/// Eigen's packet sine and cosine of x[i] for i < n (n a multiple of 8), eight at a time, up to
/// the first block holding an argument Eigen reduces on its huge-argument path; returns how
/// many were done. s or c may be x.
std::ptrdiff_t sinCos(const float* x, std::ptrdiff_t n, float* s, float* c);

/// Eigen's packet logarithm of x[i] for i < n (n a multiple of 8), up to the first block
/// holding a value that is not a normal positive finite float; returns how many were done.
std::ptrdiff_t log(const float* x, std::ptrdiff_t n, float* out);

}  // namespace avx2
}  // namespace terranav
