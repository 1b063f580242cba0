#include "live_map.hpp"

#include <cmath>

#include "terranav/core/error.hpp"

namespace terranav {
namespace {

ElevationMapperParams mapperParams(const LiveMappingOptions& o) {
  ElevationMapperParams p = o.mapper;
  p.noise = o.camera.noise;  // the mapper models the noise the camera has
  p.robot_centric = false;
  return p;
}

}  // namespace

void LiveMappingOptions::validate(const std::string& source) const {
  camera.validate(source.c_str());
  TERRANAV_REQUIRE(
      std::isfinite(camera_height_m) && camera_height_m > 0.0 && camera_height_m <= 10.0, source,
      "camera_height_m", "must be in (0, 10] m", toText(camera_height_m));
  TERRANAV_REQUIRE(std::isfinite(camera_pitch_rad) && std::abs(camera_pitch_rad) < M_PI / 2, source,
                   "camera_pitch_rad", "must be within (-pi/2, pi/2)", toText(camera_pitch_rad));
  odometry.validate(source);
  mapperParams(*this).validate(source);
}

LiveMap::LiveMap(const ElevationMap& truth, const LiveMappingOptions& options,
                 const Eigen::Isometry3d& true_base, std::uint64_t seed)
    : truth_(truth),
      options_(options),
      camera_(options.camera),
      mapper_(truth.geometry(), mapperParams(options)),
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
  mapper_.fillFootprint(estimate);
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
