#pragma once
// Probabilistic 2.5D elevation mapping from point clouds (Fankhauser, Bloesch, Gehring, Hutter
// and Siegwart 2014, "Robot-centric elevation mapping with uncertainty estimates"): every cell
// keeps a height estimate and its variance. A point is a measurement of its cell's height with
// variance sigma(range)^2; it is fused by a one-dimensional Kalman update when it agrees with
// the estimate (Mahalanobis distance below a threshold), replaces the estimate when it lies
// clearly above it (something new stands there; a height map keeps the top surface), and is
// dropped when it lies clearly below (seen through a gap or noise under a known surface).

#include <string>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/mapping/point_cloud.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// Parameters of ElevationMapper; defaults suit an RGB-D camera on a small robot.
struct ElevationMapperParams {
  RangeNoiseModel noise;
  double min_range_m = 0.1;            ///< closer returns are the robot itself or invalid
  double max_range_m = 4.0;            ///< farther returns are too noisy to keep
  double mahalanobis_threshold = 3.0;  ///< agreement test of a point with its cell's estimate
  double min_variance_m2 = 1e-8;       ///< floor of a fused variance (keeps updates alive)
  double max_variance_m2 = 0.04;       ///< cap of the motion-noise growth (0.2 m sigma)

  /// Throws InputError naming source, key and value for impossible settings.
  void validate(const std::string& source = "elevation mapper") const;
};

/// Reads a YAML file of ElevationMapperParams (keys = the field names, `noise` a map of
/// sigma_min_m and sigma_per_m2); unknown keys and impossible values are errors naming the key.
ElevationMapperParams loadElevationMapperParams(const std::string& path);

/// What one integrate() call did with its points.
struct IntegrationSummary {
  long points = 0;         ///< in the cloud
  long fused = 0;          ///< Kalman-updated a known cell
  long initialised = 0;    ///< first measurement of an unknown cell
  long replaced = 0;       ///< clearly above the estimate: became the new estimate
  long dropped_below = 0;  ///< clearly below the estimate
  long invalid = 0;        ///< not finite
  long out_of_range = 0;   ///< nearer than min_range_m or farther than max_range_m
  long off_map = 0;        ///< outside the map's rectangle

  /// One line, e.g. "3072 points: 2900 fused, 100 initialised, ...".
  std::string toString() const;
};

/// Builds an ElevationMap (elevation + variance, NaN = never seen) from point clouds.
class ElevationMapper {
 public:
  /// Throws InputError for an invalid geometry or parameters.
  explicit ElevationMapper(const GridGeometry& geometry, ElevationMapperParams params = {});

  /// Fuses every point of the cloud into the map (linear in the number of points).
  IntegrationSummary integrate(const PointCloud& cloud);

  /// Odometry drift between two scans: every known cell's variance grows by variance_m2 (capped
  /// at max_variance_m2), so older heights weigh less against new measurements.
  void addMotionVariance(double variance_m2);

  const ElevationMap& map() const { return map_; }
  const ElevationMapperParams& params() const { return params_; }

 private:
  ElevationMapperParams params_;
  ElevationMap map_;
};

}  // namespace terranav
