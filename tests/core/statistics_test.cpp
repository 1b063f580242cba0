// Confidence intervals against hand-computed values.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/statistics.hpp"

namespace terranav {
namespace {

TEST(Statistics, MeanIntervalUsesStudentsT) {
  // Mean 2, sample sd 1, n = 3: half width t(0.975, 2) * 1 / sqrt(3) = 4.303 / 1.732 = 2.484.
  const Interval r = meanInterval({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(r.estimate, 2.0);
  EXPECT_NEAR(r.high - r.estimate, 2.4843, 1e-3);
  EXPECT_NEAR(r.estimate - r.low, 2.4843, 1e-3);
  EXPECT_EQ(r.n, 3);
  const Interval one = meanInterval({5.0, NAN});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.low, 5.0);
  EXPECT_TRUE(std::isnan(meanInterval({}).estimate));
}

TEST(Statistics, WilsonIntervalStaysInsideZeroOne) {
  // 8 of 10: Wilson 95 % is [0.490, 0.943].
  const Interval r = wilsonInterval(8, 10);
  EXPECT_DOUBLE_EQ(r.estimate, 0.8);
  EXPECT_NEAR(r.low, 0.4902, 1e-3);
  EXPECT_NEAR(r.high, 0.9433, 1e-3);
  const Interval all = wilsonInterval(5, 5);
  EXPECT_DOUBLE_EQ(all.high, 1.0);
  EXPECT_LT(all.low, 1.0);
  EXPECT_GT(all.low, 0.5);
  EXPECT_TRUE(std::isnan(wilsonInterval(0, 0).estimate));
}

TEST(Statistics, BootstrapIntervalCoversTheMeanAndRepeatsForASeed) {
  std::vector<double> v;
  for (int i = 0; i < 50; ++i) v.push_back(i % 5);  // mean 2, sd 1.43
  const Interval a = bootstrapMeanInterval(v, 7), b = bootstrapMeanInterval(v, 7);
  EXPECT_DOUBLE_EQ(a.estimate, 2.0);
  EXPECT_EQ(a.n, 50);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  // Normal approximation: half width 1.96 * 1.43 / sqrt(50) = 0.40.
  EXPECT_NEAR(a.high - a.estimate, 0.40, 0.08);
  EXPECT_NEAR(a.estimate - a.low, 0.40, 0.08);
  const Interval one = bootstrapMeanInterval({3.0, NAN}, 1);
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.low, 3.0);
  EXPECT_TRUE(std::isnan(bootstrapMeanInterval({}, 1).estimate));
}

TEST(Statistics, McNemarExactMatchesTheBinomialTail) {
  EXPECT_DOUBLE_EQ(mcnemarExactP(0, 0), 1.0);
  // 0 of 6 discordant pairs for B: 2 * (1/2)^6 = 0.03125.
  EXPECT_NEAR(mcnemarExactP(6, 0), 0.03125, 1e-12);
  EXPECT_NEAR(mcnemarExactP(0, 6), 0.03125, 1e-12);
  // 2 vs 8: 2 * (1 + 10 + 45) / 1024 = 0.109375.
  EXPECT_NEAR(mcnemarExactP(2, 8), 0.109375, 1e-12);
  EXPECT_DOUBLE_EQ(mcnemarExactP(5, 5), 1.0);
}

}  // namespace
}  // namespace terranav
