#include "terranav/viz/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

// Value ranges, axis ticks and relief shading: the figure's arithmetic, without Cairo.

namespace terranav::viz {

ValueRange finiteRange(const Eigen::MatrixXf& layer) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (Eigen::Index i = 0; i < layer.size(); ++i) {
    const double v = layer.data()[i];
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  return {lo, hi};
}

std::vector<double> niceTicks(double min, double max, int target_count) {
  std::vector<double> ticks;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max) || target_count < 1) {
    if (std::isfinite(min)) ticks.push_back(min);
    return ticks;
  }
  const double raw = (max - min) / target_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * magnitude;
  const double eps = step * 1e-6;
  for (double k = std::ceil((min - eps) / step); k * step <= max + eps; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

std::string formatTick(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    // Steps such as 0.25 need one more decimal than their leading digit.
    auto scaled = [&](int d) { return step * std::pow(10.0, d); };
    while (decimals < 6 && std::abs(scaled(decimals) - std::round(scaled(decimals))) > 1e-6) {
      ++decimals;
    }
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", std::min(decimals, 6), value);
  std::string s = buffer;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // Print "-0.0" style zeros as plain zeros.
    bool all_zero = s.find_first_not_of("-0.") == std::string::npos;
    if (all_zero) s.erase(0, 1);
  }
  return s;
}

Eigen::MatrixXf reliefShading(const Eigen::MatrixXf& z, double resolution,
                              const HillshadeParams& params) {
  const Eigen::Index nx = z.rows();
  const Eigen::Index ny = z.cols();
  Eigen::MatrixXf relief(nx, ny);
  const double az = params.azimuth_deg * M_PI / 180.0;
  const double alt = params.altitude_deg * M_PI / 180.0;
  // Unit vector towards the light: azimuth clockwise from north (+y), so east (+x) = sin(az).
  const double lx = std::cos(alt) * std::sin(az);
  const double ly = std::cos(alt) * std::cos(az);
  const double lz = std::sin(alt);
  auto known = [&](Eigen::Index ix, Eigen::Index iy) {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny && std::isfinite(z(ix, iy));
  };
  // Central difference, one-sided when a neighbour is missing, zero when both are.
  auto derivative = [&](Eigen::Index ix, Eigen::Index iy, Eigen::Index dx, Eigen::Index dy) {
    const bool fwd = known(ix + dx, iy + dy);
    const bool back = known(ix - dx, iy - dy);
    if (fwd && back) return (z(ix + dx, iy + dy) - z(ix - dx, iy - dy)) / (2.0 * resolution);
    if (fwd) return (z(ix + dx, iy + dy) - z(ix, iy)) / resolution;
    if (back) return (z(ix, iy) - z(ix - dx, iy - dy)) / resolution;
    return 0.0;
  };
  for (Eigen::Index iy = 0; iy < ny; ++iy) {
    for (Eigen::Index ix = 0; ix < nx; ++ix) {
      if (!known(ix, iy)) {
        relief(ix, iy) = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const double gx = params.z_factor * derivative(ix, iy, 1, 0);
      const double gy = params.z_factor * derivative(ix, iy, 0, 1);
      // Normal of z = f(x, y) is (-gx, -gy, 1) / |.|; Lambert: shade = max(0, n . l).
      const double shade =
          std::max(0.0, (-gx * lx - gy * ly + lz) / std::sqrt(gx * gx + gy * gy + 1.0));
      const double factor = 1.0 + params.strength * (shade / lz - 1.0);
      relief(ix, iy) = static_cast<float>(std::clamp(factor, 0.0, 1.0 / lz));
    }
  }
  return relief;
}

}  // namespace terranav::viz
