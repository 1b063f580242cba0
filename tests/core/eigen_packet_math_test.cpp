// The exact packet kernels reproduce Eigen's .sin(), .cos() and .log() bit for bit, and the
// draws built on them reproduce the plain Eigen formulation (every seeded result depends on it).

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "../support/float_bits.hpp"

#include "../support/packet_widths.hpp"
#include "terranav/core/eigen_packet_math.hpp"
#include "terranav/core/random.hpp"

namespace terranav {
namespace {

/// Zero, signs, quadrant edges and their neighbours, the huge-argument thresholds, inf and NaN,
/// then uniform draws over a few ranges.
std::vector<float> hardInputs() {
  std::vector<float> v = {0.0f,
                          -0.0f,
                          1e-30f,
                          -1e-30f,
                          std::numeric_limits<float>::denorm_min(),
                          18837.99f,
                          18838.0f,
                          -18838.0f,
                          25966.0f,
                          1e6f,
                          -3e7f,
                          std::numeric_limits<float>::infinity(),
                          -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN()};
  for (int q = -16; q <= 16; ++q) {
    const float edge = static_cast<float>(q * M_PI / 4.0);
    v.push_back(edge);
    v.push_back(std::nextafter(edge, 1e9f));
    v.push_back(std::nextafter(edge, -1e9f));
  }
  RandomEngine rng(3);
  for (const double range : {1.0, 2.0 * M_PI, 50.0, 20000.0})
    for (int i = 0; i < 400; ++i)
      v.push_back(static_cast<float>((2.0 * rng.uniform() - 1.0) * range));
  // Arguments where std::sin or std::cos and Eigen's packet kernel round differently: there the
  // split between Eigen's scalar and packet elements shows. Packets are the aligned middle of a
  // long assignment.
  Eigen::ArrayXf x(4096), s(4096), c(4096);
  int found = 0;
  for (int round = 0; round < 50 && found < 200; ++round) {
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x[i] = static_cast<float>((2.0 * rng.uniform() - 1.0) * 2.0 * M_PI);
    s = x.sin();
    c = x.cos();
    for (Eigen::Index i = 4; i + 4 < x.size(); ++i)
      if (found < 200 && (floatBits(s[i]) != floatBits(std::sin(x[i])) ||
                          floatBits(c[i]) != floatBits(std::cos(x[i])))) {
        v.push_back(x[i]);
        ++found;
      }
  }
  EXPECT_EQ(found, 200);
  return v;
}

using EigenPacketMath = PacketWidthTest;
INSTANTIATE_TEST_SUITE_P(PacketWidths, EigenPacketMath, ::testing::Values(false, true),
                         packetWidthName);

TEST_P(EigenPacketMath, SinCosEqualsEigensSinAndCosForEveryDestinationAlignment) {
  const std::vector<float> inputs = hardInputs();
  // Destinations at every float offset from a 16-byte boundary, every length up to 3 packets
  // past a boundary, and the whole input set.
  Eigen::ArrayXf s_buf(inputs.size() + 4), c_buf(inputs.size() + 4);  // 16-byte aligned
  float* s_dst = s_buf.data();
  float* c_dst = c_buf.data();
  int compared = 0;
  const auto check = [&](const float* x, std::ptrdiff_t n) {
    for (int s_off = 0; s_off < 4; ++s_off)
      for (int c_off = 0; c_off < 4; ++c_off) {
        float* es = s_dst + s_off;
        float* ec = c_dst + c_off;
        Eigen::Map<Eigen::ArrayXf>(es, n) = Eigen::Map<const Eigen::ArrayXf>(x, n).sin();
        Eigen::Map<Eigen::ArrayXf>(ec, n) = Eigen::Map<const Eigen::ArrayXf>(x, n).cos();
        std::vector<float> s(static_cast<std::size_t>(n)), c(static_cast<std::size_t>(n));
        sinCosLikeEigen(x, n, s.data(), eigenPacketSpan(es, n), c.data(), eigenPacketSpan(ec, n));
        for (std::ptrdiff_t i = 0; i < n; ++i) {
          ASSERT_EQ(floatBits(s[static_cast<std::size_t>(i)]), floatBits(es[i]))
              << "sin(" << x[i] << "), n " << n << ", element " << i << ", offset " << s_off;
          ASSERT_EQ(floatBits(c[static_cast<std::size_t>(i)]), floatBits(ec[i]))
              << "cos(" << x[i] << "), n " << n << ", element " << i << ", offset " << c_off;
          ++compared;
        }
      }
  };
  const std::ptrdiff_t total = static_cast<std::ptrdiff_t>(inputs.size());
  for (std::ptrdiff_t n = 0; n <= 15; ++n)
    for (std::ptrdiff_t start = 0; start + n <= total; ++start) check(inputs.data() + start, n);
  check(inputs.data(), total);
  EXPECT_GT(compared, 10000);
}

TEST_P(EigenPacketMath, SinCosMayOverwriteItsInput) {
  std::vector<float> x = hardInputs();
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(x.size());
  std::vector<float> s(x.size()), s_ref(x.size()), c_ref(x.size());
  sinCosLikeEigen(x.data(), n, s_ref.data(), eigenPacketSpan(s_ref.data(), n), c_ref.data(),
                  eigenPacketSpan(s_ref.data() + 1, n));
  sinCosLikeEigen(x.data(), n, s.data(), eigenPacketSpan(s_ref.data(), n), x.data(),
                  eigenPacketSpan(s_ref.data() + 1, n));
  for (std::size_t i = 0; i < x.size(); ++i) {
    ASSERT_EQ(floatBits(s[i]), floatBits(s_ref[i])) << i;
    ASSERT_EQ(floatBits(x[i]), floatBits(c_ref[i])) << i;
  }
}

TEST_P(EigenPacketMath, LogEqualsEigensLogOnEveryBoxMullerInput) {
  // Every u1 fillNormal draws: (k + 1) 2^-24 for k < 2^24.
  constexpr int kCount = 1 << 24;
  Eigen::ArrayXf u(kCount), eigen_log(kCount), ours(kCount);
  for (int k = 0; k < kCount; ++k) u[k] = static_cast<float>(k + 1) * 0x1.0p-24f;
  eigen_log = u.log();
  logLikeEigen(u.data(), kCount, ours.data(), eigenPacketSpan(eigen_log.data(), kCount));
  int differing = 0;
  for (int k = 0; k < kCount; ++k) differing += floatBits(ours[k]) != floatBits(eigen_log[k]);
  EXPECT_EQ(differing, 0);
}

TEST_P(EigenPacketMath, LogEqualsEigensLogForSpecialValuesAndEveryDestinationAlignment) {
  std::vector<float> inputs = hardInputs();
  // Negative, zero, denormal and non-finite lanes, alone and beside normal ones.
  for (const float v : {-1.0f, -0.0f, 0.0f, 1e-40f, std::numeric_limits<float>::min(), 0.5f, 1.0f,
                        3e38f, std::numeric_limits<float>::infinity()})
    inputs.push_back(v);
  RandomEngine rng(5);
  for (int i = 0; i < 2000; ++i)
    inputs.push_back(
        static_cast<float>(std::ldexp(rng.uniform() + 0.5, static_cast<int>(rng() % 200) - 100)));
  const std::ptrdiff_t total = static_cast<std::ptrdiff_t>(inputs.size());
  Eigen::ArrayXf buf(total + 4);
  std::vector<float> ours(inputs.size());
  for (std::ptrdiff_t n : {std::ptrdiff_t{1}, std::ptrdiff_t{5}, std::ptrdiff_t{11}, total})
    for (std::ptrdiff_t start = 0; start + n <= total; start += n)
      for (int off = 0; off < 4; ++off) {
        const float* x = inputs.data() + start;
        float* dst = buf.data() + off;
        Eigen::Map<Eigen::ArrayXf>(dst, n) = Eigen::Map<const Eigen::ArrayXf>(x, n).log();
        logLikeEigen(x, n, ours.data(), eigenPacketSpan(dst, n));
        for (std::ptrdiff_t i = 0; i < n; ++i)
          ASSERT_EQ(floatBits(ours[static_cast<std::size_t>(i)]), floatBits(dst[i]))
              << "log(" << x[i] << "), n " << n << ", element " << i << ", offset " << off;
      }
}

/// fillNormal as it was written before the fused pass: Box-Muller over Eigen expressions.
void eigenBoxMuller(RandomEngine& rng, Eigen::Ref<Eigen::ArrayXf> out) {
  const Eigen::Index n = out.size(), pairs = (n + 1) / 2, half = n / 2;
  Eigen::ArrayXf u1(pairs), u2(pairs);
  for (Eigen::Index i = 0; i < pairs; ++i) {
    const std::uint64_t b = rng();
    u1[i] = (static_cast<float>(b >> 40) + 1.0f) * 0x1.0p-24f;
    u2[i] = static_cast<float>((b >> 16) & 0xFFFFFF) * 0x1.0p-24f;
  }
  u1 = -2.0f * u1.log();
  for (Eigen::Index i = 0; i < pairs; ++i) u1[i] = std::sqrt(u1[i]);
  u2 *= static_cast<float>(2.0 * M_PI);
  out.head(half) = u1.head(half) * u2.head(half).cos();
  out.segment(half, pairs) = u1 * u2.sin();
}

TEST_P(EigenPacketMath, FillNormalEqualsThePlainEigenFormulationBitForBit) {
  RandomEngine fused(11), plain(11);
  Eigen::ArrayXf buf_a(1030), buf_b(1030);
  for (const Eigen::Index n : {1, 2, 3, 5, 8, 9, 200, 1001})
    for (int offset = 0; offset < 4; ++offset) {
      Eigen::Ref<Eigen::ArrayXf> a = buf_a.segment(offset, n), b = buf_b.segment(offset, n);
      fused.fillNormal(a);
      eigenBoxMuller(plain, b);
      for (Eigen::Index i = 0; i < n; ++i)
        ASSERT_EQ(floatBits(a[i]), floatBits(b[i]))
            << "n " << n << ", offset " << offset << ", draw " << i;
    }
  EXPECT_EQ(fused(), plain());  // and the engines are in the same state afterwards
}

}  // namespace
}  // namespace terranav
