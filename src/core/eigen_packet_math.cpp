#include "terranav/core/eigen_packet_math.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <Eigen/Core>

#include "eigen_packet_math_avx2.hpp"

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
using Eigen::internal::Packet4i;

static_assert(ei::packet_traits<float>::HasSin && ei::packet_traits<float>::HasCos &&
                  ei::packet_traits<float>::HasLog,
              "these kernels mirror Eigen's packet sine, cosine and log (EIGEN_FAST_MATH)");

struct SinCosPacket {
  Packet4f s, c;
};

/// A constant in every lane. Eigen's pset1 goes through a register shuffle on GCC, which keeps
/// the compiler from folding the constant into the instruction that uses it.
EIGEN_ALWAYS_INLINE Packet4f broadcast(float v) { return _mm_set1_ps(v); }

/// Eigen's huge-argument path: left to Eigen.
__attribute__((noinline)) SinCosPacket hugeSinCos(const Packet4f& in) {
  return {ei::psin(in), ei::pcos(in)};
}

/// Eigen 3.4's psincos_float without FMA, once for both results.
EIGEN_ALWAYS_INLINE SinCosPacket packetSinCos(const Packet4f& in) {
  const Packet4f x_abs = ei::pabs(in);
  // Cosine's huge-argument threshold is the lower one.
  if (EIGEN_PREDICT_FALSE(ei::predux_any(ei::pcmp_le(broadcast(18838.f), x_abs))))
    return hugeSinCos(in);
  const Packet4f rounding_magic = broadcast(12582912);
  Packet4f y = ei::pmul(x_abs, broadcast(0.636619746685028076171875f));
  Packet4f y_round = ei::padd(y, rounding_magic);
  EIGEN_OPTIMIZATION_BARRIER(y_round)
  const Packet4i y_int = ei::preinterpret<Packet4i>(y_round);
  y = ei::psub(y_round, rounding_magic);

  Packet4f x = ei::pmadd(y, broadcast(-1.5703125), x_abs);
  EIGEN_OPTIMIZATION_BARRIER(x)
  x = ei::pmadd(y, broadcast(-0.000483989715576171875), x);
  EIGEN_OPTIMIZATION_BARRIER(x)
  x = ei::pmadd(y, broadcast(1.62865035235881805419921875e-07), x);
  x = ei::pmadd(y, broadcast(5.5644315544167710640977020375430583953857421875e-11), x);

  const Packet4f sign_mask = ei::pset1frombits<Packet4f>(0x80000000u);
  const Packet4i one = ei::pset1<Packet4i>(1);
  const Packet4f sin_sign = ei::pand(
      ei::pxor(in, ei::preinterpret<Packet4f>(ei::plogical_shift_left<30>(y_int))), sign_mask);
  const Packet4f cos_sign = ei::pand(
      ei::preinterpret<Packet4f>(ei::plogical_shift_left<30>(ei::padd(y_int, one))), sign_mask);
  const Packet4f poly_mask =
      ei::preinterpret<Packet4f>(ei::pcmp_eq(ei::pand(y_int, one), ei::pzero(y_int)));

  const Packet4f x2 = ei::pmul(x, x);
  Packet4f y1 = broadcast(2.4372266125283204019069671630859375e-05f);
  y1 = ei::pmadd(y1, x2, broadcast(-0.00138865201734006404876708984375f));
  y1 = ei::pmadd(y1, x2, broadcast(0.041666619479656219482421875f));
  y1 = ei::pmadd(y1, x2, broadcast(-0.5f));
  y1 = ei::pmadd(y1, x2, broadcast(1.f));
  Packet4f y2 = broadcast(-0.0001959234114083702898469196984621021329076029360294342041015625f);
  y2 = ei::pmadd(y2, x2,
                 broadcast(0.0083326873655616851693794799871284340042620897293090820312500000f));
  y2 = ei::pmadd(y2, x2,
                 broadcast(-0.1666666203982298255503735617821803316473960876464843750000000000f));
  y2 = ei::pmul(y2, x2);
  y2 = ei::pmadd(y2, x, x);

  return {ei::pxor(ei::pselect(poly_mask, y2, y1), sin_sign),
          ei::pxor(ei::pselect(poly_mask, y1, y2), cos_sign)};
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

/// Eigen 3.4's plog_float for lanes that are all normal, positive and finite, where its
/// clamping, frexp's denormal path and the final special-value selects leave every lane as is.
EIGEN_ALWAYS_INLINE Packet4f packetLogOfNormal(const Packet4f& in) {
  // frexp: mantissa in [0.5, 1), exponent + 126 as a float.
  const Packet4f biased = ei::pcast<Packet4i, Packet4f>(
      ei::plogical_shift_right<23>(ei::preinterpret<Packet4i>(ei::pabs(in))));
  const Packet4f m =
      ei::por(ei::pand(in, ei::pset1frombits<Packet4f>(~0x7f800000u)), broadcast(0.5f));
  Packet4f e = ei::padd(biased, broadcast(-126.0f));

  const Packet4f one = broadcast(1.0f);
  const Packet4f mask = ei::pcmp_lt(m, broadcast(0.707106781186547524f));
  const Packet4f tmp = ei::pand(m, mask);
  Packet4f x = ei::psub(m, one);
  e = ei::psub(e, ei::pand(one, mask));
  x = ei::padd(x, tmp);

  const Packet4f x2 = ei::pmul(x, x);
  const Packet4f x3 = ei::pmul(x2, x);
  Packet4f y = ei::pmadd(broadcast(7.0376836292E-2f), x, broadcast(-1.1514610310E-1f));
  Packet4f y1 = ei::pmadd(broadcast(-1.2420140846E-1f), x, broadcast(+1.4249322787E-1f));
  Packet4f y2 = ei::pmadd(broadcast(+2.0000714765E-1f), x, broadcast(-2.4999993993E-1f));
  y = ei::pmadd(y, x, broadcast(1.1676998740E-1f));
  y1 = ei::pmadd(y1, x, broadcast(-1.6668057665E-1f));
  y2 = ei::pmadd(y2, x, broadcast(+3.3333331174E-1f));
  y = ei::pmadd(y, x3, y1);
  y = ei::pmadd(y, x3, y2);
  y = ei::pmul(y, x3);
  y = ei::pmadd(broadcast(-0.5f), x2, y);
  x = ei::padd(x, y);
  return ei::pmadd(e, broadcast(static_cast<float>(EIGEN_LN2)), x);
}

/// Eigen's packet logarithm, through the fast kernel where every lane is a normal positive
/// finite float (ordered comparisons: a NaN lane takes Eigen's path).
EIGEN_ALWAYS_INLINE Packet4f packetLog(const Packet4f& in) {
  const Packet4f normal =
      ei::pand(ei::pcmp_le(broadcast(std::numeric_limits<float>::min()), in),
               ei::pcmp_lt(in, broadcast(std::numeric_limits<float>::infinity())));
  if (EIGEN_PREDICT_TRUE(_mm_movemask_ps(normal) == 0xF)) return packetLogOfNormal(in);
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
