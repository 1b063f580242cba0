#pragma once
// Internal to the mapping layer: the fusion step of ElevationMapper::fuse() (Fankhauser, Bloesch
// and Hutter 2018, "map fusion"). Each known cell's horizontal covariance defines
// a confidence ellipse (2.486 sigma, 95 % for two degrees of freedom, grown by half a cell
// diagonal); every known cell inside it contributes with weight = the probability mass of the
// cell's Gaussian over that neighbour's square, as the product of one-dimensional CDF
// differences along the ellipse's axes. The fused height is the weighted mean, the fused
// variance that of the weighted mixture, sum w (v_i + (h_i - mean)^2) / sum w (v_i each raw
// cell's height variance, relief included): the height at the cell is one of its neighbours'
// with the probability of the cell's data being there. It
// does not assume the neighbours' errors independent (the variance of their weighted mean
// held 15 % of the truth within 2 sigma under drifting odometry in a trial of `terranav bench
// mapping`, where a scan's pose error moves all its cells alike); with exact odometry it is
// conservative (99.8-100 %). The
// lower bound is the smallest h_i - 2 sigma_i with at least 1 % of the weight at or below it, the
// upper bound the largest h_i + 2 sigma_i with at least 1 % at or above it (the weighted 1 %
// and 99 % quantiles).
// Kernels (taps and weights) are built for the ellipse's axes quantised to 1/16 cell and its
// angle to 1/64 of pi, and cached: after a motion update every cell's covariance differs a
// little, and building hundreds of taps per cell would dominate the fusion.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "terranav/mapping/elevation_mapper.hpp"

namespace terranav::mapping_detail {

/// The taps of one confidence ellipse.
struct FusionKernel {
  struct Tap {
    int dx, dy;
    double weight;
  };
  std::vector<Tap> taps;
  bool bounds_are_extremes = false;  ///< every tap weighs >= 1 % of the kernel: min/max exact
};

/// Reusable state of the fusion: the kernel cache and the quantiles' scratch.
struct FusionScratch {
  std::unordered_map<std::uint64_t, FusionKernel> kernels;  ///< by quantised ellipse
  double resolution = 0.0;                                  ///< the cache's cell size
  const FusionKernel* last = nullptr;                       ///< kernel of the last covariance
  float key_xx = -1.0f, key_yy = -1.0f, key_xy = 0.0f;      ///< that covariance
  std::vector<std::pair<double, double>> values;            ///< (h - 2 sigma, weight): lower bound
  std::vector<std::pair<double, double>> upper;  ///< (-(h + 2 sigma), weight): upper bound
  Eigen::MatrixXf variance;                      ///< height variance of every raw cell
  Eigen::MatrixXf two_sigma;                     ///< 2 sigma of every raw cell
};

/// Fuses `raw` (circular storage) into `out` (window order; resized when needed).
void fuseLayers(const RawElevationLayers& raw, double min_variance_m2, FusionScratch& scratch,
                FusedElevationMap& out);

}  // namespace terranav::mapping_detail
