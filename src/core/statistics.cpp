#include "terranav/core/statistics.hpp"

#include "terranav/core/random.hpp"

namespace terranav {
namespace {

// Two-sided 95 % quantile of Student's t with `df` degrees of freedom.
double studentT975(int df) {
  static const double kTable[] = {12.706, 4.303, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
                                  2.228,  2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110,
                                  2.101,  2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060,
                                  2.056,  2.052, 2.048, 2.045, 2.042, 2.040};
  if (df <= 30) return kTable[df - 1];
  return 1.96 + 2.4 / df;  // within 0.002 of the exact quantile beyond 30
}

}  // namespace

Interval meanInterval(const std::vector<double>& values) {
  Interval r;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++r.n;
  if (r.n == 0) return r;
  r.estimate = sum / r.n;
  if (r.n == 1) {
    r.low = r.high = r.estimate;
    return r;
  }
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - r.estimate) * (v - r.estimate);
  const double half = studentT975(r.n - 1) * std::sqrt(ss / (r.n - 1) / r.n);
  r.low = r.estimate - half;
  r.high = r.estimate + half;
  return r;
}

Interval wilsonInterval(int successes, int n) {
  Interval r;
  r.n = n;
  if (n <= 0) return r;
  const double z = 1.959964, p = static_cast<double>(successes) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2.0) / (1.0 + z2n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2n / (4.0 * n)) / (1.0 + z2n);
  r.estimate = p;
  r.low = std::max(0.0, centre - half);
  r.high = std::min(1.0, centre + half);
  return r;
}

Interval bootstrapMeanInterval(const std::vector<double>& values, std::uint64_t seed,
                               int resamples) {
  std::vector<double> x;
  for (double v : values)
    if (std::isfinite(v)) x.push_back(v);
  Interval r;
  r.n = static_cast<int>(x.size());
  if (x.empty()) return r;
  double sum = 0.0;
  for (double v : x) sum += v;
  r.estimate = sum / r.n;
  if (r.n == 1 || resamples < 2) {
    r.low = r.high = r.estimate;
    return r;
  }
  RandomEngine rng(seed);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double s = 0.0;
    for (int i = 0; i < r.n; ++i) s += x[static_cast<std::size_t>(rng.uniform() * r.n)];
    m = s / r.n;
  }
  std::sort(means.begin(), means.end());
  r.low = nearestRank(means, 0.025);
  r.high = nearestRank(means, 0.975);
  return r;
}

double mcnemarExactP(int only_a, int only_b) {
  const int n = only_a + only_b, k = std::min(only_a, only_b);
  if (n <= 0) return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2), summed in log space (n may be thousands).
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                     n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

}  // namespace terranav
