#pragma once
// Exact float square roots in bulk. Eigen's packet sqrt under EIGEN_FAST_MATH (its default,
// which also gives the vectorised sin and cos MPPI needs) is rsqrtps plus a Newton step, whose
// bits differ between CPU vendors; sqrtps and sqrtss are correctly rounded on every x86-64, so
// seeded results that take a sqrt stay the same on any machine.

#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terranav {

/// x[i] = sqrt(x[i]) for i < n, correctly rounded.
inline void sqrtInPlace(float* x, std::ptrdiff_t n) {
  std::ptrdiff_t i = 0;
#if defined(__SSE2__)
  for (; i + 4 <= n; i += 4) _mm_storeu_ps(x + i, _mm_sqrt_ps(_mm_loadu_ps(x + i)));
#endif
  for (; i < n; ++i) x[i] = std::sqrt(x[i]);
}

}  // namespace terranav
