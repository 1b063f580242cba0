#include "live_map.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/core/error.hpp"

namespace terranav {
namespace {

// The mapper's settings; with a footprint radius, its fills reach one cell of `resolution_m`
// beyond it (the paper's 0.4 and 0.25 m fills suit its 0.2 m footprint; the camera never sees
// the ground beside the robot, and unknown cells under a larger robot stop its controller).
ElevationMapperParams mapperParams(const LiveMappingOptions& o, double footprint_radius_m = 0.0,
                                   double resolution_m = 0.0) {
  ElevationMapperParams p = o.mapper;
  p.noise = o.camera.noise;  // the mapper models the noise the camera has
  p.robot_centric = false;
  if (footprint_radius_m > 0.0) {
    const double cover = footprint_radius_m + resolution_m;
    p.footprint_fill.radius_m = std::max(p.footprint_fill.radius_m, cover);
    p.footprint_fill.startup_radius_m = std::max(p.footprint_fill.startup_radius_m, cover);
  }
  return p;
}

// The truth's rectangle at the live map's resolution (the same origin, whole cells covering it).
GridGeometry liveGeometry(const GridGeometry& truth, double resolution_m) {
  if (resolution_m <= 0.0) return truth;
  TERRANAV_REQUIRE(
      resolution_m >= 0.25 * truth.resolution, "navigate", "resolution_m",
      "must be 0 or at least a quarter of the map's cell size " + toText(truth.resolution) + " m",
      toText(resolution_m));
  GridGeometry g = truth;
  g.resolution = resolution_m;
  g.size_x = std::max(
      1, static_cast<int>(std::ceil(truth.size_x * truth.resolution / resolution_m - 1e-9)));
  g.size_y = std::max(
      1, static_cast<int>(std::ceil(truth.size_y * truth.resolution / resolution_m - 1e-9)));
  return g;
}

ElevationMapper liveMapper(const ElevationMap& truth, const LiveMappingOptions& o,
                           double footprint_radius_m) {
  const GridGeometry g = liveGeometry(truth.geometry(), o.resolution_m);
  return ElevationMapper(g, mapperParams(o, footprint_radius_m, g.resolution));
}

}  // namespace

void LiveMappingOptions::validate(const std::string& source) const {
  camera.validate(source.c_str());
  TERRANAV_REQUIRE(
      std::isfinite(camera_height_m) && camera_height_m > 0.0 && camera_height_m <= 10.0, source,
      "camera_height_m", "must be in (0, 10] m", toText(camera_height_m));
  TERRANAV_REQUIRE(std::isfinite(camera_pitch_rad) && std::abs(camera_pitch_rad) < M_PI / 2, source,
                   "camera_pitch_rad", "must be within (-pi/2, pi/2)", toText(camera_pitch_rad));
  TERRANAV_REQUIRE(std::isfinite(resolution_m) && resolution_m >= 0.0 && resolution_m <= 10.0,
                   source, "resolution_m", "must be in [0, 10] m (0: the truth's)",
                   toText(resolution_m));
  odometry.validate(source);
  mapperParams(*this).validate(source);
}

LiveMap::LiveMap(const ElevationMap& truth, const LiveMappingOptions& options,
                 const Eigen::Isometry3d& true_base, std::uint64_t seed, double footprint_radius_m)
    : truth_(truth),
      options_(options),
      camera_(options.camera),
      mapper_(liveMapper(truth, options, footprint_radius_m)),
      odometry_(options.odometry, true_base, deriveSeed(seed, 1)),
      camera_rng_(deriveSeed(seed, 2)) {
  mount_ = Eigen::Isometry3d::Identity();
  mount_.translation() = Eigen::Vector3d(0.0, 0.0, options.camera_height_m);
  mount_.linear() =
      Eigen::AngleAxisd(options.camera_pitch_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

Pose2 LiveMap::estimatedPose() const {
  const Eigen::Isometry3d& e = odometry_.estimate();
  return {e.translation().x(), e.translation().y(), yawPitchRoll(e.linear())[0]};
}

const ElevationMap& LiveMap::update(const Eigen::Isometry3d& true_base) {
  const Eigen::Isometry3d& estimate = odometry_.estimate();
  const PointCloud cloud = camera_.captureInSensorFrame(truth_, true_base * mount_, camera_rng_);
  const Eigen::Vector2d at = estimate.translation().head<2>();
  mapper_.predictMotion(at, odometry_.takeMotionCovariance());
  // A robot tipping over (on its side, on its roof) stands on no footprint; the run ends on the
  // plant's tip event, and until then the scan still counts.
  if (ElevationMapper::standsOnFootprint(estimate)) mapper_.fillFootprint(estimate);
  mapper_.integrate(cloud, estimate * mount_,
                    sensorPoseCovariance(odometry_.attitudeCovariance(),
                                         estimate.linear() * mount_.translation()));
  if (options_.fuse) {
    current_ = &mapper_.fuse().map;
  } else {
    raw_ = mapper_.map();
    current_ = &raw_;
  }
  return *current_;
}

}  // namespace terranav
