#include "terranav/terrain/terrain_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "terrain_analysis_internal.hpp"

namespace terranav {
using namespace analysis_detail;

void computeSockLayers(const ElevationMap& map, const TerrainAnalysisParams& params,
                       Eigen::MatrixXf& sock_score, Eigen::MatrixXf& traversability,
                       MaskLayer& traversable) {
  params.validate();
  requireLayerMatchesGeometry(map, "Sock traversability");
  const int nx = map.sizeX();
  const int ny = map.sizeY();
  const double res = map.resolution();
  const int delta = params.sockDeltaCells(res);
  const float alpha = static_cast<float>(params.sock_alpha);
  const float beta = 1.0f - alpha;
  const float lambda = static_cast<float>(params.sock_lambda);
  // p = exp(-lambda S) > 0.5  <=>  S < ln 2 / lambda.
  const float threshold = static_cast<float>(std::log(2.0) / params.sock_lambda);
  const std::uint8_t unknown_value = params.unknown_is_traversable ? 1 : 0;
  sock_score.resize(nx, ny);
  traversability.resize(nx, ny);
  traversable.resize(nx, ny);
  const float just_above_half = std::nextafter(0.5f, 1.0f);
  // Paper: S_h = |z(i, j + D) - z(i, j - D)| / (2 D eps), S_v likewise along the other axis;
  // here the denominator is the actual distance (one-sided at the border) and a map one cell
  // wide along an axis has no difference along it (0). Unknown inputs make S NaN by arithmetic:
  // (z_c - z_c) adds 0, or NaN when the cell itself is unknown.
  const auto inverseSpan = [res](int lo, int hi) {
    return hi > lo ? static_cast<float>(1.0 / ((hi - lo) * res)) : 0.0f;
  };
  const float inv_full = static_cast<float>(1.0 / (2 * delta * res));
  const int mid_begin = std::min(delta, nx);
  const int mid_end = std::max(mid_begin, nx - delta);
  for (int iy = 0; iy < ny; ++iy) {
    const int y_lo = std::max(iy - delta, 0);
    const int y_hi = std::min(iy + delta, ny - 1);
    const float inv_y = inverseSpan(y_lo, y_hi);
    const float* __restrict zc = map.elevation().data() + static_cast<std::size_t>(iy) * nx;
    const float* __restrict zd = map.elevation().data() + static_cast<std::size_t>(y_lo) * nx;
    const float* __restrict zu = map.elevation().data() + static_cast<std::size_t>(y_hi) * nx;
    float* __restrict s = sock_score.data() + static_cast<std::size_t>(iy) * nx;
    const auto scoreAt = [&](int ix) {
      const int x_lo = std::max(ix - delta, 0);
      const int x_hi = std::min(ix + delta, nx - 1);
      s[ix] = alpha * std::abs(zc[x_hi] - zc[x_lo]) * inverseSpan(x_lo, x_hi) +
              beta * std::abs(zu[ix] - zd[ix]) * inv_y + (zc[ix] - zc[ix]);
    };
    for (int ix = 0; ix < mid_begin; ++ix) scoreAt(ix);
    for (int ix = mid_begin; ix < mid_end; ++ix)
      s[ix] = alpha * std::abs(zc[ix + delta] - zc[ix - delta]) * inv_full +
              beta * std::abs(zu[ix] - zd[ix]) * inv_y + (zc[ix] - zc[ix]);
    for (int ix = std::max(mid_end, mid_begin); ix < nx; ++ix) scoreAt(ix);

    // p = exp(-lambda S) through Eigen's vectorised exp; exp(NaN) stays NaN.
    float* __restrict p = traversability.data() + static_cast<std::size_t>(iy) * nx;
    Eigen::Map<Eigen::ArrayXf>(p, nx) = (-lambda * Eigen::Map<const Eigen::ArrayXf>(s, nx)).exp();
    std::uint8_t* __restrict free = traversable.data() + static_cast<std::size_t>(iy) * nx;
    for (int ix = 0; ix < nx; ++ix) {
      const float score = s[ix];
      const bool known = score == score;
      const bool is_free = score < threshold;
      // Keep the stored p on the same side of 0.5 as the mask despite rounding.
      const float prob = is_free ? std::max(p[ix], just_above_half) : std::min(p[ix], 0.5f);
      p[ix] = known ? prob : kNaNf;
      free[ix] = known ? (is_free ? 1 : 0) : unknown_value;
    }
  }
}

}  // namespace terranav
