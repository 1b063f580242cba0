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

}  // namespace
}  // namespace terranav
