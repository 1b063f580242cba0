#include "terranav/core/eigen_packet_math.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include <Eigen/Core>

#include "eigen_packet_math_avx2.hpp"
#include "packet_kernels.hpp"

namespace terranav {
namespace ei = Eigen::internal;

EigenPacketSpan eigenPacketSpan(const float* dst, std::ptrdiff_t n) {
  // Eigen's linear vectorised assignment: scalars up to the first aligned packet, whole packets,
  // then scalars again (AssignEvaluator.h, LinearVectorizedTraversal).
  constexpr std::ptrdiff_t kPacket = ei::packet_traits<float>::size;
  if (kPacket == 1) return {n, n};
  constexpr int kAlignment = kPacket * sizeof(float);  // Eigen aligns a packet to its size
  const std::ptrdiff_t begin = ei::first_aligned<kAlignment>(dst, n);
  return {begin, begin + (n - begin) / kPacket * kPacket};
}

namespace {

bool cpuHasAvx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();  // this runs from a static initialiser, maybe before libgcc's own
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

std::atomic<bool> g_avx2_enabled{cpuHasAvx2()};

}  // namespace

bool useAvx2PacketMath(bool enabled) {
  return g_avx2_enabled.exchange(enabled && cpuHasAvx2(), std::memory_order_relaxed);
}

#if defined(EIGEN_VECTORIZE_SSE2) && !defined(EIGEN_VECTORIZE_AVX) &&                 \
    !defined(EIGEN_HAS_SINGLE_INSTRUCTION_MADD) && EIGEN_VERSION_AT_LEAST(3, 4, 0) && \
    !EIGEN_VERSION_AT_LEAST(3, 4, 90)
namespace {

using Eigen::internal::Packet4f;

static_assert(ei::packet_traits<float>::HasSin && ei::packet_traits<float>::HasCos &&
                  ei::packet_traits<float>::HasLog,
              "these kernels mirror Eigen's packet sine, cosine and log (EIGEN_FAST_MATH)");

/// Four lanes for packet_kernels.hpp (Eigen's SSE2 packet operations, bit for bit).
struct Sse2 {
  using F = __m128;
  using I = __m128i;
  static constexpr int kAllLanes = 0xF;
  static F set1(float v) { return _mm_set1_ps(v); }
  static F fromBits(unsigned v) { return _mm_castsi128_ps(_mm_set1_epi32(static_cast<int>(v))); }
  static F add(F a, F b) { return _mm_add_ps(a, b); }
  static F sub(F a, F b) { return _mm_sub_ps(a, b); }
  static F mul(F a, F b) { return _mm_mul_ps(a, b); }
  static F and_(F a, F b) { return _mm_and_ps(a, b); }
  static F or_(F a, F b) { return _mm_or_ps(a, b); }
  static F xor_(F a, F b) { return _mm_xor_ps(a, b); }
  static F abs(F a) { return and_(a, fromBits(0x7fffffffu)); }
  static F select(F mask, F a, F b) { return or_(_mm_andnot_ps(mask, b), and_(mask, a)); }
  static F cmplt(F a, F b) { return _mm_cmplt_ps(a, b); }
  static F cmple(F a, F b) { return _mm_cmple_ps(a, b); }
  static int movemask(F a) { return _mm_movemask_ps(a); }
  static I asInt(F a) { return _mm_castps_si128(a); }
  static F asFloat(I a) { return _mm_castsi128_ps(a); }
  static F toFloat(I a) { return _mm_cvtepi32_ps(a); }
  static I set1I(int v) { return _mm_set1_epi32(v); }
  static I zeroI() { return _mm_setzero_si128(); }
  static I addI(I a, I b) { return _mm_add_epi32(a, b); }
  static I andI(I a, I b) { return _mm_and_si128(a, b); }
  static I cmpeqI(I a, I b) { return _mm_cmpeq_epi32(a, b); }
  template <int kBits>
  static I shiftLeft(I a) {
    return _mm_slli_epi32(a, kBits);
  }
  template <int kBits>
  static I shiftRight(I a) {
    return _mm_srli_epi32(a, kBits);
  }
};

struct SinCosPacket {
  Packet4f s, c;
};

/// Eigen's huge-argument path: left to Eigen.
__attribute__((noinline)) SinCosPacket hugeSinCos(const Packet4f& in) {
  return {ei::psin(in), ei::pcos(in)};
}

EIGEN_ALWAYS_INLINE SinCosPacket packetSinCos(const Packet4f& in) {
  if (EIGEN_PREDICT_FALSE(packet_kernels::anyHugeAngle<Sse2>(in))) return hugeSinCos(in);
  SinCosPacket p;
  packet_kernels::sinCos<Sse2>(in, p.s, p.c);
  return p;
}

/// The block at i lane by lane, from a copy of its inputs (s or c may be x): a block Eigen would
/// have split, or the tail.
void sinCosBlockByLane(const float* x, std::ptrdiff_t i, std::ptrdiff_t n, float* s,
                       EigenPacketSpan s_span, float* c, EigenPacketSpan c_span) {
  alignas(16) float in[4] = {0.0f, 0.0f, 0.0f, 0.0f}, sv[4], cv[4];
  const std::ptrdiff_t lanes = std::min<std::ptrdiff_t>(4, n - i);
  std::copy(x + i, x + i + lanes, in);
  const SinCosPacket p = packetSinCos(ei::pload<Packet4f>(in));
  ei::pstore(sv, p.s);
  ei::pstore(cv, p.c);
  for (std::ptrdiff_t j = 0; j < lanes; ++j) {
    s[i + j] = s_span.contains(i + j) ? sv[j] : std::sin(in[j]);
    c[i + j] = c_span.contains(i + j) ? cv[j] : std::cos(in[j]);
  }
}

/// Eigen's packet logarithm, through the fast kernel where every lane is a normal positive
/// finite float.
EIGEN_ALWAYS_INLINE Packet4f packetLog(const Packet4f& in) {
  if (EIGEN_PREDICT_TRUE(packet_kernels::allNormalPositive<Sse2>(in)))
    return packet_kernels::logOfNormalPositive<Sse2>(in);
  return ei::plog(in);
}

}  // namespace

void sinCosLikeEigen(const float* x, std::ptrdiff_t n, float* s, EigenPacketSpan s_span, float* c,
                     EigenPacketSpan c_span) {
  const bool avx2 = g_avx2_enabled.load(std::memory_order_relaxed);
  // Blocks of four from x[0]; those wholly inside both spans go as packets (eight at a time
  // with AVX2).
  const std::ptrdiff_t lo = (std::max(s_span.begin, c_span.begin) + 3) / 4 * 4;
  const std::ptrdiff_t hi = std::max(lo, std::min({s_span.end, c_span.end, n}) / 4 * 4);
  for (std::ptrdiff_t i = 0; i < std::min(lo, n); i += 4)
    sinCosBlockByLane(x, i, n, s, s_span, c, c_span);
  for (std::ptrdiff_t i = lo; i < hi; i += 4) {
    if (avx2) i += avx2::sinCos(x + i, (hi - i) / 8 * 8, s + i, c + i);
    if (i >= hi) break;
    const SinCosPacket p = packetSinCos(ei::ploadu<Packet4f>(x + i));
    ei::pstoreu(s + i, p.s);
    ei::pstoreu(c + i, p.c);
  }
  for (std::ptrdiff_t i = hi; i < n; i += 4) sinCosBlockByLane(x, i, n, s, s_span, c, c_span);
}

void logLikeEigen(const float* x, std::ptrdiff_t n, float* out, EigenPacketSpan span) {
  const bool avx2 = g_avx2_enabled.load(std::memory_order_relaxed);
  std::ptrdiff_t i = 0;
  for (; i < std::min(span.begin, n); ++i) out[i] = std::log(x[i]);
  for (; i + 4 <= span.end; i += 4) {
    if (avx2) i += avx2::log(x + i, (span.end - i) / 8 * 8, out + i);
    if (i + 4 > span.end) break;
    ei::pstoreu(out + i, packetLog(ei::ploadu<Packet4f>(x + i)));
  }
  for (; i < n; ++i) out[i] = std::log(x[i]);
}

#else

void sinCosLikeEigen(const float* x, std::ptrdiff_t n, float* s, EigenPacketSpan, float* c,
                     EigenPacketSpan) {
  // Other packet widths or FMA: Eigen's own expressions (their split follows s and c here).
  Eigen::Map<const Eigen::ArrayXf> in(x, n);
  if (c == x) {
    Eigen::Map<Eigen::ArrayXf>(s, n) = in.sin();
    Eigen::Map<Eigen::ArrayXf>(c, n) = in.cos();
  } else {
    Eigen::Map<Eigen::ArrayXf>(c, n) = in.cos();
    Eigen::Map<Eigen::ArrayXf>(s, n) = in.sin();
  }
}

void logLikeEigen(const float* x, std::ptrdiff_t n, float* out, EigenPacketSpan) {
  Eigen::Map<Eigen::ArrayXf>(out, n) = Eigen::Map<const Eigen::ArrayXf>(x, n).log();
}

#endif

}  // namespace terranav
