#pragma once
// Simulated depth camera over a ground-truth elevation map: a pinhole grid of rays, each marched
// through the map's columns (every cell a flat top at its height; steps and boxes keep their
// walls) until it passes below the surface and refined by bisection; the range gets Gaussian
// noise sigma(range) along the ray. The point cloud it returns feeds
// ElevationMapper in simulation and tests.

#include <Eigen/Geometry>

#include "terranav/core/random.hpp"
#include "terranav/mapping/point_cloud.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Intrinsics and limits. Defaults: a 58 x 45 degree RGB-D camera, subsampled to 80 x 60 rays.
struct DepthCameraParams {
  int width_px = 80;
  int height_px = 60;
  double horizontal_fov_rad = 1.012;
  double vertical_fov_rad = 0.785;
  double min_range_m = 0.3;
  double max_range_m = 4.0;
  RangeNoiseModel noise;  ///< set both coefficients to 0 for exact ranges

  /// Throws InputError naming source, key and value for impossible settings.
  void validate(const char* source = "depth camera") const;
};

class DepthCamera {
 public:
  /// Camera pose at `position` (map frame) looking along heading yaw_rad, tilted pitch_down_rad
  /// below the horizon (negative: up).
  static Eigen::Isometry3d mountedPose(const Eigen::Vector3d& position, double yaw_rad,
                                       double pitch_down_rad);

  /// Throws InputError for invalid parameters.
  explicit DepthCamera(DepthCameraParams params = {});

  /// One depth image as a point cloud in the map frame. The camera looks along the x axis of
  /// `camera_in_map` (y left, z up); rays that hit nothing within max_range_m, leave the map or
  /// reach unknown cells return no point. Deterministic for a given engine state.
  PointCloud capture(const ElevationMap& truth, const Eigen::Isometry3d& camera_in_map,
                     RandomEngine& rng) const;

  const DepthCameraParams& params() const { return params_; }

 private:
  DepthCameraParams params_;
};

}  // namespace terranav
