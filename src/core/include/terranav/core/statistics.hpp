#pragma once
// Small order statistics shared by the commands and the experiments.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranav {

/// Value at quantile q (0..1] of ascending `sorted` values by the nearest-rank rule; `sorted`
/// must not be empty.
template <typename T>
double nearestRank(const std::vector<T>& sorted, double q) {
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[std::clamp<std::size_t>(k, 1, sorted.size()) - 1]);
}

/// A point estimate with a two-sided 95 % confidence interval.
struct Interval {
  double estimate = NAN;
  double low = NAN;
  double high = NAN;
  int n = 0;
};

/// Mean of `values` with Student's t interval at 95 % (n >= 2; with one value the interval is
/// that value, with none everything is NaN). Non-finite values are skipped.
Interval meanInterval(const std::vector<double>& values);

/// Share successes / n with the Wilson score interval at 95 % (n >= 1; NaN for n = 0).
Interval wilsonInterval(int successes, int n);

/// Mean of `values` with the percentile bootstrap interval at 95 % (`resamples` resamples drawn
/// from `seed`, so the interval is reproducible). Non-finite values are skipped; one value gives
/// that value, none NaN. For paired comparisons pass the per-pair differences.
Interval bootstrapMeanInterval(const std::vector<double>& values, std::uint64_t seed,
                               int resamples = 2000);

/// Two-sided exact McNemar test of paired successes: `only_a` pairs where A succeeded and B
/// failed, `only_b` the reverse; the p-value of the binomial test of only_a against
/// Binomial(only_a + only_b, 1/2) (1 when there is no discordant pair).
double mcnemarExactP(int only_a, int only_b);

}  // namespace terranav
