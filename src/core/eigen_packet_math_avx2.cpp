#include "eigen_packet_math_avx2.hpp"

#if defined(__x86_64__) && defined(__AVX2__) && !defined(__FMA__)
#include <immintrin.h>

namespace terranav {
namespace avx2 {
namespace {

__m256 k(float v) { return _mm256_set1_ps(v); }
__m256 bitsAsFloat(unsigned v) {
  return _mm256_castsi256_ps(_mm256_set1_epi32(static_cast<int>(v)));
}
/// Eigen's pmadd without FMA: a product, rounded, then a sum.
__m256 madd(__m256 a, __m256 b, __m256 c) { return _mm256_add_ps(_mm256_mul_ps(a, b), c); }
/// Eigen's pselect(mask, a, b).
__m256 select(__m256 mask, __m256 a, __m256 b) { return _mm256_blendv_ps(b, a, mask); }

}  // namespace

std::ptrdiff_t sinCos(const float* x, std::ptrdiff_t n, float* s, float* c) {
  const __m256 abs_mask = bitsAsFloat(0x7fffffffu), sign_mask = bitsAsFloat(0x80000000u);
  const __m256i one = _mm256_set1_epi32(1);
  std::ptrdiff_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 in = _mm256_loadu_ps(x + i);
    const __m256 x_abs = _mm256_and_ps(in, abs_mask);
    if (_mm256_movemask_ps(_mm256_cmp_ps(k(18838.f), x_abs, _CMP_LE_OQ)) != 0) break;
    const __m256 magic = k(12582912.f);
    const __m256 y_round =
        _mm256_add_ps(_mm256_mul_ps(x_abs, k(0.636619746685028076171875f)), magic);
    const __m256i y_int = _mm256_castps_si256(y_round);
    const __m256 y = _mm256_sub_ps(y_round, magic);
    __m256 r = madd(y, k(-1.5703125f), x_abs);
    r = madd(y, k(-0.000483989715576171875f), r);
    r = madd(y, k(1.62865035235881805419921875e-07f), r);
    r = madd(y, k(5.5644315544167710640977020375430583953857421875e-11f), r);

    const __m256 sin_sign = _mm256_and_ps(
        _mm256_xor_ps(in, _mm256_castsi256_ps(_mm256_slli_epi32(y_int, 30))), sign_mask);
    const __m256 cos_sign = _mm256_and_ps(
        _mm256_castsi256_ps(_mm256_slli_epi32(_mm256_add_epi32(y_int, one), 30)), sign_mask);
    const __m256 poly_mask = _mm256_castsi256_ps(
        _mm256_cmpeq_epi32(_mm256_and_si256(y_int, one), _mm256_setzero_si256()));

    const __m256 r2 = _mm256_mul_ps(r, r);
    __m256 y1 = k(2.4372266125283204019069671630859375e-05f);
    y1 = madd(y1, r2, k(-0.00138865201734006404876708984375f));
    y1 = madd(y1, r2, k(0.041666619479656219482421875f));
    y1 = madd(y1, r2, k(-0.5f));
    y1 = madd(y1, r2, k(1.f));
    __m256 y2 = k(-0.0001959234114083702898469196984621021329076029360294342041015625f);
    y2 = madd(y2, r2, k(0.0083326873655616851693794799871284340042620897293090820312500000f));
    y2 = madd(y2, r2, k(-0.1666666203982298255503735617821803316473960876464843750000000000f));
    y2 = _mm256_mul_ps(y2, r2);
    y2 = madd(y2, r, r);

    _mm256_storeu_ps(s + i, _mm256_xor_ps(select(poly_mask, y2, y1), sin_sign));
    _mm256_storeu_ps(c + i, _mm256_xor_ps(select(poly_mask, y1, y2), cos_sign));
  }
  return i;
}

std::ptrdiff_t log(const float* x, std::ptrdiff_t n, float* out) {
  const __m256 abs_mask = bitsAsFloat(0x7fffffffu);
  const __m256 min_normal = bitsAsFloat(0x00800000u), inf = bitsAsFloat(0x7f800000u);
  const __m256 one = k(1.0f);
  std::ptrdiff_t i = 0;
  for (; i + 8 <= n; i += 8) {
    const __m256 in = _mm256_loadu_ps(x + i);
    const __m256 normal = _mm256_and_ps(_mm256_cmp_ps(min_normal, in, _CMP_LE_OQ),
                                        _mm256_cmp_ps(in, inf, _CMP_LT_OQ));
    if (_mm256_movemask_ps(normal) != 0xFF) break;
    const __m256 biased =
        _mm256_cvtepi32_ps(_mm256_srli_epi32(_mm256_castps_si256(_mm256_and_ps(in, abs_mask)), 23));
    const __m256 m = _mm256_or_ps(_mm256_and_ps(in, bitsAsFloat(~0x7f800000u)), k(0.5f));
    __m256 e = _mm256_add_ps(biased, k(-126.0f));
    const __m256 mask = _mm256_cmp_ps(m, k(0.707106781186547524f), _CMP_LT_OQ);
    const __m256 tmp = _mm256_and_ps(m, mask);
    __m256 r = _mm256_sub_ps(m, one);
    e = _mm256_sub_ps(e, _mm256_and_ps(one, mask));
    r = _mm256_add_ps(r, tmp);

    const __m256 r2 = _mm256_mul_ps(r, r);
    const __m256 r3 = _mm256_mul_ps(r2, r);
    __m256 y = madd(k(7.0376836292E-2f), r, k(-1.1514610310E-1f));
    __m256 y1 = madd(k(-1.2420140846E-1f), r, k(+1.4249322787E-1f));
    __m256 y2 = madd(k(+2.0000714765E-1f), r, k(-2.4999993993E-1f));
    y = madd(y, r, k(1.1676998740E-1f));
    y1 = madd(y1, r, k(-1.6668057665E-1f));
    y2 = madd(y2, r, k(+3.3333331174E-1f));
    y = madd(y, r3, y1);
    y = madd(y, r3, y2);
    y = _mm256_mul_ps(y, r3);
    y = madd(k(-0.5f), r2, y);
    r = _mm256_add_ps(r, y);
    _mm256_storeu_ps(out + i, madd(e, k(0.693147180559945309417232121458176568f), r));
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
