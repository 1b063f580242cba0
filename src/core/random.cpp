#include "terranav/core/random.hpp"

#include <cmath>

#include "terranav/core/eigen_packet_math.hpp"
#include "terranav/core/exact_math.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace terranav {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

RandomEngine::RandomEngine(std::uint64_t seed) {
  for (auto& s : state_.s) s = splitmix64(seed);
}

void RandomEngine::fillNormal(Eigen::Ref<Eigen::ArrayXf> out) {
  const Eigen::Index n = out.size();
  const Eigen::Index pairs = (n + 1) / 2;
  if (scratch_u1_.size() < pairs) {
    scratch_u1_.resize(pairs);
    scratch_u2_.resize(pairs);
  }
  // Two 24-bit uniforms per 64-bit draw, u1 in (0, 1] so log(u1) is finite, and u2 scaled to an
  // angle. The engine's state lives in locals for the loop, so that it stays in registers.
  const float two_pi = static_cast<float>(2.0 * M_PI);
  State local = state_;
  float* u1_out = scratch_u1_.data();
  float* u2_out = scratch_u2_.data();
  Eigen::Index i = 0;
#if defined(__SSE2__)
  // Four draws at a time: the 24-bit fields convert exactly, so the lanes equal the scalar loop.
  const __m128i low24 = _mm_set1_epi64x(0xFFFFFF);
  for (; i + 4 <= pairs; i += 4) {
    const std::uint64_t d0 = local.next(), d1 = local.next(), d2 = local.next();
    const std::uint64_t d3 = local.next();
    const __m128i a = _mm_set_epi64x(static_cast<long long>(d1), static_cast<long long>(d0));
    const __m128i b = _mm_set_epi64x(static_cast<long long>(d3), static_cast<long long>(d2));
    // The low 32 bits of each 64-bit lane, four lanes into one register.
    const auto low_words = [](__m128i p, __m128i q) {
      return _mm_cvtepi32_ps(_mm_castps_si128(
          _mm_shuffle_ps(_mm_castsi128_ps(p), _mm_castsi128_ps(q), _MM_SHUFFLE(2, 0, 2, 0))));
    };
    const __m128 high = low_words(_mm_srli_epi64(a, 40), _mm_srli_epi64(b, 40));
    const __m128 mid = low_words(_mm_and_si128(_mm_srli_epi64(a, 16), low24),
                                 _mm_and_si128(_mm_srli_epi64(b, 16), low24));
    _mm_storeu_ps(u1_out + i,
                  _mm_mul_ps(_mm_add_ps(high, _mm_set1_ps(1.0f)), _mm_set1_ps(0x1.0p-24f)));
    _mm_storeu_ps(u2_out + i,
                  _mm_mul_ps(_mm_mul_ps(mid, _mm_set1_ps(0x1.0p-24f)), _mm_set1_ps(two_pi)));
  }
#endif
  for (; i < pairs; ++i) {
    const std::uint64_t bits = local.next();
    u1_out[i] = (static_cast<float>(bits >> 40) + 1.0f) * 0x1.0p-24f;
    u2_out[i] = static_cast<float>((bits >> 16) & 0xFFFFFF) * 0x1.0p-24f * two_pi;
  }
  state_ = local;
  auto u1 = scratch_u1_.head(pairs);
  auto u2 = scratch_u2_.head(pairs);
  logLikeEigen(u1.data(), pairs, u1.data(), eigenPacketSpan(u1.data(), pairs));
  u1 *= -2.0f;
  sqrtInPlace(u1.data(), pairs);  // radius, exact on every CPU (exact_math.hpp)
  // The first half takes the cosines, the second the sines (one fused pass).
  const Eigen::Index half = n / 2;
  float* sines = out.data() + half;
  sinCosLikeEigen(u2.data(), pairs, sines, eigenPacketSpan(sines, pairs), u2.data(),
                  eigenPacketSpan(out.data(), half));
  out.head(half) = u1.head(half) * u2.head(half);
  out.segment(half, pairs) *= u1;
}

std::uint64_t deriveSeed(std::uint64_t base_seed, std::uint64_t stream) {
  std::uint64_t x = base_seed ^ (0xd1b54a32d192ed03ULL * (stream + 1));
  return splitmix64(x);
}

}  // namespace terranav
