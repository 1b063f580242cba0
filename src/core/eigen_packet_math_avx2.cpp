#include "eigen_packet_math_avx2.hpp"

#if defined(__x86_64__) && defined(__AVX2__) && !defined(__FMA__)
#include <immintrin.h>

#include "packet_kernels.hpp"

namespace terranav {
namespace avx2 {
namespace {

/// Eight lanes for packet_kernels.hpp.
struct Avx2 {
  using F = __m256;
  using I = __m256i;
  static constexpr int kAllLanes = 0xFF;
  static F set1(float v) { return _mm256_set1_ps(v); }
  static F fromBits(unsigned v) {
    return _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(v)));
  }
  static F add(F a, F b) { return _mm256_add_ps(a, b); }
  static F sub(F a, F b) { return _mm256_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm256_mul_ps(a, b); }
  static F and_(F a, F b) { return _mm256_and_ps(a, b); }
  static F or_(F a, F b) { return _mm256_or_ps(a, b); }
  static F xor_(F a, F b) { return _mm256_xor_ps(a, b); }
  static F abs(F a) { return and_(a, fromBits(0x7fffffffu)); }
  static F select(F mask, F a, F b) { return _mm256_blendv_ps(b, a, mask); }
  static F cmplt(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static F cmple(F a, F b) { return _mm256_cmp_ps(a, b, _CMP_LE_OQ); }
  static int movemask(F a) { return _mm256_movemask_ps(a); }
  static I asInt(F a) { return _mm256_castps_si256(a); }
  static F asFloat(I a) { return _mm256_castsi256_ps(a); }
  static F toFloat(I a) { return _mm256_cvtepi32_ps(a); }
  static I set1I(int v) { return _mm256_set1_epi32(v); }
  static I zeroI() { return _mm256_setzero_si256(); }
  static I addI(I a, I b) { return _mm256_add_epi32(a, b); }
  static I andI(I a, I b) { return _mm256_and_si256(a, b); }
  static I cmpeqI(I a, I b) { return _mm256_cmpeq_epi32(a, b); }
  template <int kBits>
  static I shiftLeft(I a) {
    return _mm256_slli_epi32(a, kBits);
  }
  template <int kBits>
  static I shiftRight(I a) {
    return _mm256_srli_epi32(a, kBits);
  }
};

}  // namespace

std::ptrdiff_t sinCos(const float* x, std::ptrdiff_t n, float* s, float* c) {
  std::ptrdiff_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 in = _mm256_loadu_ps(x + i);
    if (packet_kernels::anyHugeAngle<Avx2>(in)) break;
    __m256 ps, pc;
    packet_kernels::sinCos<Avx2>(in, ps, pc);
    _mm256_storeu_ps(s + i, ps);
    _mm256_storeu_ps(c + i, pc);
  }
  return i;
}

std::ptrdiff_t log(const float* x, std::ptrdiff_t n, float* out) {
  std::ptrdiff_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 in = _mm256_loadu_ps(x + i);
    if (!packet_kernels::allNormalPositive<Avx2>(in)) break;
    _mm256_storeu_ps(out + i, packet_kernels::logOfNormalPositive<Avx2>(in));
  }
  return i;
}

}  // namespace avx2
}  // namespace terranav

#else

namespace terranav {
namespace avx2 {
std::ptrdiff_t sinCos(const float*, std::ptrdiff_t, float*, float*) { return 0; }
std::ptrdiff_t log(const float*, std::ptrdiff_t, float*) { return 0; }
}  // namespace avx2
}  // namespace terranav

#endif
