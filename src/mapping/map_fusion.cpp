#include "map_fusion.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace terranav::mapping_detail {
namespace {

// 95 % confidence ellipse for two degrees of freedom: sqrt(chi^2_2(0.9545)) = 2.486 sigma.
constexpr double kEllipseSigmas = 2.486;
// Weight of each bound's tail: the lower bound has 1 % of the weight at or below it, the upper
// 1 % at or above it (the 1 % and 99 % quantiles).
constexpr double kTailWeight = 0.01;
// A tap's weight is at least this (as in Fankhauser's implementation: a cell inside the
// ellipse always counts a little).
constexpr double kMinWeight = 2.0 * std::numeric_limits<float>::epsilon();

// The standard normal CDF on [0, 8] at 1/512 steps, linearly interpolated (error below 2e-7):
// four evaluations per tap make std::erfc the fusion's cost otherwise.
class NormalCdf {
 public:
  NormalCdf() {
    for (int i = 0; i <= kSize; ++i)
      table_[i] = 0.5 * std::erfc(-(static_cast<double>(i) / kPerUnit) / std::sqrt(2.0));
  }
  double operator()(double x) const {
    const double a = std::abs(x) * kPerUnit;
    double p = 1.0;
    if (a < kSize) {
      const int i = static_cast<int>(a);
      const double f = a - i;
      p = table_[i] + f * (table_[i + 1] - table_[i]);
    }
    return x < 0.0 ? 1.0 - p : p;
  }

 private:
  static constexpr int kPerUnit = 512;
  static constexpr int kSize = 8 * kPerUnit;
  std::array<double, kSize + 1> table_{};
};

const NormalCdf& normalCdf() {
  static const NormalCdf cdf;
  return cdf;
}

// Probability mass of N(0, sigma^2) over [|c| - r/2, |c| + r/2].
double massOverCell(double c, double half_cell, double sigma) {
  const NormalCdf& cdf = normalCdf();
  const double a = std::abs(c);
  return cdf((a + half_cell) / sigma) - cdf((a - half_cell) / sigma);
}

// The taps of the ellipse with axes s1 >= s2 (sigmas, m) along angle theta on cells of size res.
FusionKernel buildKernel(double s1, double s2, double theta, double res) {
  FusionKernel k;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double grow = res * M_SQRT1_2;  // conservative inclusion of cells (half a diagonal)
  const double a1 = kEllipseSigmas * s1 + grow, a2 = kEllipseSigmas * s2 + grow;
  const int ex = static_cast<int>(std::ceil(std::hypot(a1 * ct, a2 * st) / res));
  const int ey = static_cast<int>(std::ceil(std::hypot(a1 * st, a2 * ct) / res));
  const double half = 0.5 * res;
  double total = 0.0;
  for (int dy = -ey; dy <= ey; ++dy)
    for (int dx = -ex; dx <= ex; ++dx) {
      const double ox = dx * res, oy = dy * res;
      const double u = ct * ox + st * oy, v = -st * ox + ct * oy;  // in the ellipse's axes
      if ((u / a1) * (u / a1) + (v / a2) * (v / a2) > 1.0) continue;
      const double w = std::max(kMinWeight, massOverCell(u, half, s1) * massOverCell(v, half, s2));
      k.taps.push_back({dx, dy, w});
      total += w;
    }
  k.bounds_are_extremes = true;
  for (const FusionKernel::Tap& t : k.taps)
    if (t.weight < kTailWeight * total) k.bounds_are_extremes = false;
  return k;
}

// The (cached) kernel of the covariance [[xx, xy], [xy, yy]] (m^2): its eigen decomposition,
// axes quantised to 1/16 cell, angle to 1/64 of pi (none for a circle).
const FusionKernel& kernelFor(float xx, float yy, float xy, double res, FusionScratch& s) {
  const double a = xx, c = yy, b = xy;
  const double mean = 0.5 * (a + c), diff = 0.5 * (a - c);
  const double root = std::sqrt(diff * diff + b * b);
  const double l1 = mean + root, l2 = std::max(mean - root, 0.0);
  constexpr double kSteps = 16.0, kAngles = 64.0;
  const auto q1 = std::max<std::int64_t>(1, std::llround(std::sqrt(l1) / res * kSteps));
  const auto q2 = std::max<std::int64_t>(1, std::llround(std::sqrt(l2) / res * kSteps));
  // theta in (-pi/2, pi/2], the direction of the larger axis.
  const double theta = 0.5 * std::atan2(2.0 * b, a - c);
  const std::int64_t qa =
      q1 == q2 ? 0 : std::llround((theta + 0.5 * M_PI) / M_PI * kAngles) % std::llround(kAngles);
  const std::uint64_t key = (static_cast<std::uint64_t>(q1) << 40) |
                            (static_cast<std::uint64_t>(q2) << 16) | static_cast<std::uint64_t>(qa);
  if (s.resolution != res || s.kernels.size() > 4096) {
    s.kernels.clear();
    s.resolution = res;
  }
  auto it = s.kernels.find(key);
  if (it == s.kernels.end()) {
    const double angle = static_cast<double>(qa) / kAngles * M_PI - 0.5 * M_PI;
    it =
        s.kernels.emplace(key, buildKernel(res * q1 / kSteps, res * q2 / kSteps, angle, res)).first;
  }
  return it->second;
}

// Smallest value with at least p of the total weight at or below it. The tail is short (p is
// 1 %), so the smallest values are sorted a few at a time instead of sorting them all.
double lowerTail(std::vector<std::pair<double, double>>& values, double total, double p) {
  const std::size_t n = values.size();
  for (std::size_t k = std::min<std::size_t>(16, n);; k = std::min(4 * k, n)) {
    std::partial_sort(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k),
                      values.end());
    double cumulative = 0.0;
    for (std::size_t i = 0; i < k; ++i) {
      cumulative += values[i].second;
      if (cumulative >= p * total) return values[i].first;
    }
    if (k == n) return values[n - 1].first;
  }
}

}  // namespace

void fuseLayers(const RawElevationLayers& raw, double min_variance_m2, FusionScratch& scratch,
                FusedElevationMap& out) {
  const ElevationMap& m = raw.map;
  const GridGeometry& g = m.geometry();
  const int nx = g.size_x, ny = g.size_y;
  if (out.map.sizeX() != nx || out.map.sizeY() != ny) {
    out.map = ElevationMap(g);
    out.lower_bound.resize(nx, ny);
    out.upper_bound.resize(nx, ny);
    out.source.resize(nx, ny);
  } else if (out.map.geometry().origin != g.origin) {
    out.map.setOrigin(g.origin);  // the window moved
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::MatrixXf& height = m.elevation();
  // Every cell's height variance and 2 sigma once, not once per tap.
  scratch.variance.resize(nx, ny);
  for (Eigen::Index k = 0; k < scratch.variance.size(); ++k)
    scratch.variance(k) = raw.heightVariance(k);
  scratch.two_sigma = 2.0f * scratch.variance.array().sqrt();
  const Eigen::MatrixXf& two_sigma = scratch.two_sigma;
  const Eigen::MatrixXf& variance = scratch.variance;
  for (int iy = 0; iy < ny; ++iy) {
    const int sy = raw.storageY(iy);
    for (int ix = 0; ix < nx; ++ix) {
      const int sx = raw.storageX(ix);
      out.source(ix, iy) = raw.source(sx, sy);
      const float hc = height(sx, sy);
      if (std::isnan(hc)) {
        out.map.at(ix, iy) = nan;
        out.map.variance()(ix, iy) = 0.0f;
        out.lower_bound(ix, iy) = out.upper_bound(ix, iy) = nan;
        continue;
      }
      const float xx = raw.hvar_xx(sx, sy), yy = raw.hvar_yy(sx, sy), xy = raw.hvar_xy(sx, sy);
      if (!scratch.last || xx != scratch.key_xx || yy != scratch.key_yy || xy != scratch.key_xy) {
        scratch.last = &kernelFor(xx, yy, xy, g.resolution, scratch);
        scratch.key_xx = xx;
        scratch.key_yy = yy;
        scratch.key_xy = xy;
      }
      const FusionKernel& kernel = *scratch.last;
      // Heights relative to the centre cell's keep the mixture variance free of cancellation.
      double w_sum = 0.0, wd = 0.0, wd2 = 0.0, wv = 0.0;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      scratch.values.clear();
      scratch.upper.clear();
      for (const FusionKernel::Tap& t : kernel.taps) {
        const int jx = ix + t.dx, jy = iy + t.dy;
        if (jx < 0 || jy < 0 || jx >= nx || jy >= ny) continue;
        const int tx = raw.storageX(jx), ty = raw.storageY(jy);
        const float h = height(tx, ty);
        if (std::isnan(h)) continue;
        const double d = static_cast<double>(h) - hc;
        w_sum += t.weight;
        wd += t.weight * d;
        wd2 += t.weight * d * d;
        wv += t.weight * variance(tx, ty);
        const double low = h - two_sigma(tx, ty), high = h + two_sigma(tx, ty);
        if (kernel.bounds_are_extremes) {
          lo = std::min(lo, low);
          hi = std::max(hi, high);
        } else {
          scratch.values.emplace_back(low, t.weight);
          scratch.upper.emplace_back(-high, t.weight);
        }
      }
      const double mean_d = wd / w_sum;
      out.map.at(ix, iy) = static_cast<float>(hc + mean_d);
      out.map.variance()(ix, iy) =
          static_cast<float>(std::max(wv / w_sum + wd2 / w_sum - mean_d * mean_d, min_variance_m2));
      if (!kernel.bounds_are_extremes) {
        // The largest value with at least 1 % of the weight at or above it, by symmetry.
        lo = lowerTail(scratch.values, w_sum, kTailWeight);
        hi = -lowerTail(scratch.upper, w_sum, kTailWeight);
      }
      out.lower_bound(ix, iy) = static_cast<float>(lo);
      out.upper_bound(ix, iy) = static_cast<float>(hi);
    }
  }
}

}  // namespace terranav::mapping_detail
