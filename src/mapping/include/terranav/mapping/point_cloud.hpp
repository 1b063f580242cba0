#pragma once
// A depth sensor's measurement: points in the map frame and the sensor position they were seen
// from (the noise model and the range limit need it).

#include <Eigen/Core>

namespace terranav {

/// Points (3 x N, metres, map frame) seen from `origin`. Invalid returns may be NaN.
struct PointCloud {
  Eigen::Matrix3Xf points;
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();

  long size() const { return static_cast<long>(points.cols()); }
};

/// Height noise of a depth measurement at range r: sigma(r) = sigma_min + sigma_per_m2 * r^2
/// (structured-light and stereo sensors; Nguyen, Izadi and Lovell 2012 for the Kinect).
struct RangeNoiseModel {
  double sigma_min_m = 0.002;
  double sigma_per_m2 = 0.0015;  ///< m of sigma per m^2 of range

  double sigma(double range_m) const { return sigma_min_m + sigma_per_m2 * range_m * range_m; }
  /// Throws InputError naming source and key for negative or non-finite coefficients.
  void validate(const char* source) const;
};

}  // namespace terranav
