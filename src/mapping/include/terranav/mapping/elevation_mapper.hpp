#pragma once
// Probabilistic 2.5D elevation mapping from point clouds, after Fankhauser, Bloesch, Gehring,
// Hutter and Siegwart (2014), "Robot-centric elevation mapping with uncertainty estimates", and
// Fankhauser, Bloesch and Hutter (2018), "Probabilistic terrain mapping for mobile robots with
// uncertain localization", the method the reference paper uses (section "Mapping").
//
// Every raw cell keeps a height h, its variance and the covariance of its horizontal position.
// Per scan:
//  - moveTo(robot position): a robot-centric map shifts its window by whole cells (a circular
//    buffer: no cell is copied; the cells that leave become unknown); a fixed map stays;
//  - predictMotion(robot position, motion covariance): the odometry's uncertainty since the
//    last scan grows every known cell's height variance (z) and horizontal covariance (x, y,
//    and yaw times the cell's lever arm to the robot; Fankhauser et al. 2014, robot-centric
//    formulation);
//  - fillFootprint(base pose): the camera never sees the ground under the robot, so the
//    unobserved cells there take the height of the robot's support plane, with a large
//    variance (the paper's fill, 0.4 m at start-up, 0.25 m afterwards);
//  - integrate(cloud, sensor pose, pose covariance): first, rays that passed clearly below a
//    known cell's height lower it (visibility clearing); then each point is a measurement of
//    its cell's height with variance sigma_p^2 = J_S Sigma_S J_S^T + J Sigma J^T (sensor noise
//    and pose uncertainty, first-order error propagation), fused by a one-dimensional Kalman
//    update when it agrees with the cell (Mahalanobis test), taken as the new height when
//    clearly above (a height map keeps the top surface), dropped when clearly below (seen
//    through a gap, or noise under a known surface).
//    Beside the Kalman state, what the points say about relief inside the cell (a slope's or a
//    staircase's steps, a wall's foot), which no number of points averages away: the scatter
//    of the fused points beyond what their noise explains (chi-square test, 1 % false alarms),
//    and the largest jump between two surfaces seen there (a point replaced the estimate or
//    was dropped). A cell's height variance is the Kalman variance plus that relief variance;
//    the heights themselves do not depend on it.
// On request:
//  - fuse(): each cell's height and variance from the cells inside the confidence ellipse of
//    its horizontal covariance, weighted by their probability mass, with lower and upper bounds
//    (Fankhauser 2018, "map fusion").

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/mapping/depth_noise.hpp"
#include "terranav/mapping/point_cloud.hpp"
#include "terranav/mapping/pose_covariance.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

/// The paper's fill of the cells under the robot (section "Mapping").
struct FootprintFillParams {
  bool enabled = true;
  double startup_radius_m = 0.4;  ///< radius of the first fill (robot on unmapped ground)
  double radius_m = 0.25;         ///< radius of every later fill (holes under the robot)
  double variance_m2 = 0.0025;    ///< (5 cm)^2: large; the first real measurement replaces it
};

/// Parameters of ElevationMapper; defaults suit an RGB-D camera on a small robot.
struct ElevationMapperParams {
  DepthNoiseModel noise;               ///< default: the range model, 2 mm + 1.5 mm per m^2 of range
  double min_range_m = 0.1;            ///< closer returns are the robot itself or invalid
  double max_range_m = 4.0;            ///< farther returns are too noisy to keep
  double mahalanobis_threshold = 3.0;  ///< agreement test of a point with its cell's estimate
  double min_variance_m2 = 1e-8;       ///< floor of a fused variance (keeps updates alive)
  double max_variance_m2 = 0.04;       ///< cap of the motion-noise growth (0.2 m sigma)
  /// Horizontal sigma of a fresh measurement, in cells (Fankhauser et al.: half a cell).
  double min_horizontal_sigma_cells = 0.5;
  /// Cap of the horizontal growth (5 cm sigma: a cell that uncertain is better re-measured than
  /// spread; the fusion's time follows the ellipse's area, ~150 taps at 2 cm cells).
  double max_horizontal_variance_m2 = 0.0025;
  bool visibility_clearing = true;  ///< rays clearly below a known cell lower it to the ray
  FootprintFillParams footprint_fill;
  /// moveTo() keeps the robot at the window's centre; false: a fixed map (moveTo does nothing).
  bool robot_centric = false;

  /// Throws InputError naming source, key and value for impossible settings.
  void validate(const std::string& source = "elevation mapper") const;
};

/// Reads a YAML file of ElevationMapperParams (keys = the field names; `noise` a map of `model`,
/// a preset (range, structured_light, active_stereo), and the coefficients sigma_min_m,
/// sigma_per_m2, offset_m, lateral_per_m that override it; `footprint_fill` a map of its
/// fields); unknown keys and impossible values are errors naming the key.
ElevationMapperParams loadElevationMapperParams(const std::string& path);

/// What one integrate() call did with its points.
struct IntegrationSummary {
  long points = 0;         ///< in the cloud
  long fused = 0;          ///< Kalman-updated a known cell
  long initialised = 0;    ///< first measurement of an unknown, filled or cleared cell
  long replaced = 0;       ///< clearly above the estimate: became the new estimate
  long dropped_below = 0;  ///< clearly below the estimate
  long invalid = 0;        ///< not finite, or behind a depth sensor
  long out_of_range = 0;   ///< nearer than min_range_m or farther than max_range_m
  long off_map = 0;        ///< outside the map's rectangle
  long cleared = 0;        ///< cell lowerings by visibility clearing

  /// One line, e.g. "3072 points: 2900 fused, 100 initialised, ...".
  std::string toString() const;
};

/// Where a known cell's height came from.
enum class CellSource : std::uint8_t {
  kUnknown = 0,  ///< no height (NaN)
  kMeasured,     ///< points
  kFilled,       ///< the footprint fill, not measured since
  kCleared,      ///< lowered by a ray that passed below it, not measured since
};
using CellSourceLayer = Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic>;

/// What a cell's measurements say about the relief inside it, one column per cell in storage
/// order: the weighted moments (weights 1 / variance) of the measurements its estimate fused
/// since it was last replaced, and the largest jump between two surfaces it has seen since it
/// was first measured (a point clearly above its estimate, which replaced it, or clearly
/// below, which was dropped).
struct CellScatter {
  /// Sum of weights, count, mean, sum w (z - mean)^2, (largest jump / 2)^2.
  enum Row { kWeight = 0, kCount, kMean, kM2, kJump };
  Eigen::Matrix<float, 5, Eigen::Dynamic> moments;

  /// The variance of the relief inside cell k, m^2: the larger of
  ///  - the fused measurements' scatter beyond their noise: 0 unless sum w (z - mean)^2
  ///    exceeds its chi-square(n - 1) 99 % quantile, else the excess over n - 1 per unit
  ///    weight, scaled by n / (n - 1) (unbiased for equal weights);
  ///  - (jump / 2)^2: the cell holds two surfaces and its estimate is one of them, the variance
  ///    of an even choice between the two.
  double excessVariance(Eigen::Index k) const;
  /// Starts cell k afresh at its first measurement z of variance var_z.
  void reset(Eigen::Index k, double z, double var_z);
  /// Forgets everything about cell k (unknown, filled or cleared).
  void clear(Eigen::Index k) { moments.col(k).setZero(); }
  /// Cell k's estimate jumped by `jump` up to z (variance var_z): the moments restart at z,
  /// the largest jump is kept.
  void replace(Eigen::Index k, double z, double var_z, double jump);
  /// A point `jump` metres from cell k's estimate was dropped.
  void seeJump(Eigen::Index k, double jump);
  /// Adds a measurement z of variance var_z to cell k (Welford's weighted update).
  void add(Eigen::Index k, double z, double var_z);
};

/// The mapper's raw layers, a circular buffer over the window: window cell (ix, iy) is stored
/// at ((ix + start.ix) mod size_x, (iy + start.iy) mod size_y); map's geometry is the window's.
struct RawElevationLayers {
  ElevationMap map;                  ///< height and its Kalman variance, in storage order
  CellIndex start;                   ///< storage index of window cell (0, 0)
  Eigen::MatrixXf hvar_xx, hvar_yy;  ///< variances of a cell's horizontal position, m^2
  Eigen::MatrixXf hvar_xy;           ///< their covariance, m^2
  CellSourceLayer source;            ///< CellSource of each cell
  CellScatter scatter;               ///< the fused measurements' moments

  /// The height variance of the cell stored at linear index k: the Kalman variance plus the
  /// excess scatter of its measurements (relief inside the cell), m^2.
  float heightVariance(Eigen::Index k) const {
    return map.variance()(k) + static_cast<float>(scatter.excessVariance(k));
  }

  /// Storage column of window column ix (0 <= ix < size_x).
  int storageX(int ix) const {
    const int s = ix + start.ix;
    return s >= map.sizeX() ? s - map.sizeX() : s;
  }
  /// Storage row of window row iy (0 <= iy < size_y).
  int storageY(int iy) const {
    const int s = iy + start.iy;
    return s >= map.sizeY() ? s - map.sizeY() : s;
  }
};

/// The result of fuse(), in window order over the window's geometry.
struct FusedElevationMap {
  ElevationMap map;  ///< fused height and variance; NaN where the raw cell is unknown
  /// Smallest h - 2 sigma over the ellipse with 1 % of the weight at or below it, m.
  Eigen::MatrixXf lower_bound;
  /// Largest h + 2 sigma over the ellipse with 1 % of the weight at or above it, m.
  Eigen::MatrixXf upper_bound;
  CellSourceLayer source;  ///< CellSource of the raw cell
};

/// Builds an elevation map (raw layers, and a fused map on request) from point clouds.
class ElevationMapper {
 public:
  /// Throws InputError for an invalid geometry or parameters. The geometry is the initial window
  /// (robot-centric) or the whole map (fixed).
  explicit ElevationMapper(const GridGeometry& geometry, ElevationMapperParams params = {});
  ~ElevationMapper();
  ElevationMapper(ElevationMapper&&) noexcept;
  ElevationMapper& operator=(ElevationMapper&&) noexcept;

  /// Fuses a cloud whose points are in the map frame, seen from cloud.origin, without the
  /// sensor's orientation: a point's height variance is noise.axialSigma(range)^2 (the whole
  /// sensor error counted vertically). Linear in the number of points (visibility clearing:
  /// in the cells each ray crosses).
  IntegrationSummary integrate(const PointCloud& cloud_in_map);

  /// Fuses a cloud whose points p are in the frame of a sensor at `sensor_in_map` (x forward,
  /// y left, z up; cloud.origin is not used), whose pose has covariance
  /// `sensor_pose_covariance` (the attitude from an IMU, the mount's calibration). With
  /// a = R p, the point's height variance is
  ///   noise.heightVariance(p, R) + J Sigma J^T,  J = (0, 0, 1, a_y, -a_x, 0),
  /// the sensor Jacobian J_S = e_z^T R and the pose Jacobian of Fankhauser et al. (2014); the
  /// horizontal and yaw parts of the pose do not move a point's height.
  IntegrationSummary integrate(const PointCloud& cloud_in_sensor,
                               const Eigen::Isometry3d& sensor_in_map,
                               const PoseCovariance& sensor_pose_covariance);

  /// Fills the unknown cells whose centres lie within the fill radius (horizontal distance) of
  /// the base frame's origin with the height of the plane through that origin normal to the
  /// base frame's z axis (the robot's support plane), variance footprint_fill.variance_m2. The
  /// first call uses startup_radius_m, later ones radius_m. Returns the cells filled (0 when
  /// disabled). Throws InputError unless standsOnFootprint(base_in_map).
  long fillFootprint(const Eigen::Isometry3d& base_in_map);
  /// A finite base tilted by at most 80 degrees: beyond that its support plane is no height map
  /// (the robot lies on its side or its roof).
  static bool standsOnFootprint(const Eigen::Isometry3d& base_in_map);

  /// The robot (now at robot_xy) moved with covariance `motion_covariance` since the last call
  /// (map frame, e.g. OdometrySimulator::takeMotionCovariance): every known cell's variance
  /// grows by its z variance, its horizontal covariance by J Sigma J^T over (x, y, yaw) with
  /// J = [I2, (-(c - r)_y, (c - r)_x)] for a cell at c (the yaw error swings it about the
  /// robot); roll and pitch are not used. Capped by max_variance_m2 and
  /// max_horizontal_variance_m2. Throws InputError for a non-finite covariance or a negative
  /// variance.
  void predictMotion(const Eigen::Vector2d& robot_xy, const PoseCovariance& motion_covariance);

  /// Odometry drift between two scans as one number: every known cell's variance grows by
  /// variance_m2 (capped at max_variance_m2), so older heights weigh less against new
  /// measurements.
  void addMotionVariance(double variance_m2);

  /// Robot-centric: shifts the window by whole cells so that `center` lies in its central cell;
  /// the cells that leave it become unknown, no cell is copied. Returns whether it moved. A
  /// fixed map does nothing and returns false.
  bool moveTo(const Eigen::Vector2d& center);

  /// Fuses the raw layers (see the file comment) into fused() and returns it. Reuses its
  /// buffers; allocates only the first time.
  const FusedElevationMap& fuse();
  /// The result of the last fuse() (empty before the first).
  const FusedElevationMap& fused() const { return fused_; }

  /// The raw map in window order: heights and their variances (RawElevationLayers::
  /// heightVariance). After moveTo() wrapped the buffer, the first call reorders the storage
  /// once (moveTo itself never copies cells); every call copies the layers into the result.
  const ElevationMap& map();
  /// Every raw layer as stored (circular order: see RawElevationLayers).
  const RawElevationLayers& raw() const { return raw_; }
  /// The window's geometry (its origin moves with moveTo).
  const GridGeometry& geometry() const { return raw_.map.geometry(); }
  const ElevationMapperParams& params() const { return params_; }

 private:
  struct Scratch;

  // Applies one height measurement z (variance var_z) to the cell stored at linear index k
  // (sx + sy size_x).
  void measure(Eigen::Index k, double z, double var_z, IntegrationSummary& s);
  // Lowers the known cells under the segment from `from` to `to` (map frame) that it passes
  // more than the Mahalanobis threshold below (variance var_ray); returns how many.
  long clearAlongRay(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double var_ray);
  // The common part of both integrate() overloads (elevation_mapper.cpp).
  template <typename Prepare>
  IntegrationSummary integratePoints(long count, const Eigen::Vector3d& sensor, Prepare&& prepare);

  ElevationMapperParams params_;
  RawElevationLayers raw_;
  FusedElevationMap fused_;
  ElevationMap window_map_;           // what map() returns
  std::unique_ptr<Scratch> scratch_;  // the fusion's kernel and quantile buffers
  float min_hvar_ = 0.0f;             // (min_horizontal_sigma_cells * resolution)^2
  long fills_ = 0;                    // fillFootprint calls so far
};

}  // namespace terranav
