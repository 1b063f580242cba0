#pragma once
// Small order statistics shared by the commands and the experiments.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace terranav {

/// Value at quantile q (0..1] of ascending `sorted` values by the nearest-rank rule; `sorted`
/// must not be empty.
template <typename T>
double nearestRank(const std::vector<T>& sorted, double q) {
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[std::clamp<std::size_t>(k, 1, sorted.size()) - 1]);
}

}  // namespace terranav
