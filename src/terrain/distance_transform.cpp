#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "terranav/core/error.hpp"
#include "terranav/core/exact_math.hpp"

namespace terranav {

void distanceToBlocked(const MaskLayer& free_mask, double resolution, Eigen::MatrixXf& out) {
  TERRANAV_REQUIRE(std::isfinite(resolution) && resolution > 0.0, "distance transform",
                   "resolution", "must be a positive number of metres", toText(resolution));
  const int nx = static_cast<int>(free_mask.rows());
  const int ny = static_cast<int>(free_mask.cols());
  out.resize(nx, ny);
  if (nx == 0 || ny == 0) return;

  // Pass 1, along y for all columns at once (memory runs along x): out = |iy - nearest blocked
  // iy'| in the same column, far when the column has none (exact small integers in float).
  const float far = static_cast<float>(nx + ny + 2);
  const std::uint8_t* mask = free_mask.data();
  float* g = out.data();
  for (int ix = 0; ix < nx; ++ix) g[ix] = mask[ix] == 0 ? 0.0f : far;
  for (int iy = 1; iy < ny; ++iy) {
    const std::uint8_t* __restrict m = mask + static_cast<std::size_t>(iy) * nx;
    const float* __restrict prev = g + static_cast<std::size_t>(iy - 1) * nx;
    float* __restrict cur = g + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix)
      cur[ix] = static_cast<float>(m[ix] != 0) * std::min(prev[ix] + 1.0f, far);
  }
  for (int iy = ny - 2; iy >= 0; --iy) {
    const float* __restrict next = g + static_cast<std::size_t>(iy + 1) * nx;
    float* __restrict cur = g + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) cur[ix] = std::min(cur[ix], next[ix] + 1.0f);
  }

  // Pass 2, along x per row: lower envelope of the parabolas (ix - q)^2 + g(q)^2
  // (Felzenszwalb and Huttenlocher 2012), linear in the row length; then metres. Parabolas q and
  // v meet at s = (h(q) - h(v)) / (2 (q - v)), h(i) = g(i)^2 + i^2. Every quantity is an integer
  // (exact in double up to 2^53), so each boundary is kept as the fraction num / den (den > 0)
  // and compared by cross-multiplying: exact, and no division on the loop's dependency chain.
  // -inf is (-1, 0) and +inf is (1, 0).
  std::vector<double> h(nx), num(nx + 1), den(nx + 1);
  std::vector<int> vertex(nx);
  const float inf = std::numeric_limits<float>::infinity();
  for (int iy = 0; iy < ny; ++iy) {
    float* row = g + static_cast<std::size_t>(iy) * nx;
    int k = -1;
    for (int q = 0; q < nx; ++q) {
      if (row[q] >= far) continue;  // no parabola: nothing blocked in this column
      const double hq = static_cast<double>(row[q]) * row[q] + static_cast<double>(q) * q;
      if (k >= 0) {
        // Pop while s <= bound[k]; bound[0] = -inf stops it, so k stays >= 0.
        while ((hq - h[k]) * den[k] <= num[k] * (2.0 * (q - vertex[k]))) --k;
      }
      const double s_num = k >= 0 ? hq - h[k] : -1.0;
      const double s_den = k >= 0 ? 2.0 * (q - vertex[k]) : 0.0;
      ++k;
      vertex[k] = q;
      h[k] = hq;
      num[k] = s_num;
      den[k] = s_den;
      num[k + 1] = 1.0;
      den[k + 1] = 0.0;
    }
    if (k < 0) {
      std::fill(row, row + nx, inf);
      continue;
    }
    int j = 0;
    double qd = 0.0;
    for (int q = 0; q < nx; ++q, qd += 1.0) {
      while (num[j + 1] < qd * den[j + 1]) ++j;  // bound[j + 1] < q
      const double v = vertex[j];
      row[q] = static_cast<float>(h[j] + qd * (qd - 2.0 * v));  // (q - v)^2 + g(v)^2
    }
    sqrtInPlace(row, nx);  // exact on every CPU (exact_math.hpp)
    Eigen::Map<Eigen::ArrayXf>(row, nx) *= static_cast<float>(resolution);
  }
}

Eigen::MatrixXf distanceToBlocked(const MaskLayer& free_mask, double resolution) {
  Eigen::MatrixXf out;
  distanceToBlocked(free_mask, resolution, out);
  return out;
}

}  // namespace terranav
