#pragma once
// The mapping half of the closed loop: a depth camera on the robot over the ground truth, the
// simulated odometry, and the elevation mapper over the truth's rectangle (a fixed map).

#include <cstdint>

#include <Eigen/Geometry>

#include "terranav/core/random.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/odometry.hpp"
#include "terranav/navigation/navigation_loop.hpp"

namespace terranav {

class LiveMap {
 public:
  /// Starts the odometry at the robot's true base pose. With footprint_radius_m > 0 the
  /// footprint fills reach at least one cell beyond the robot's footprint.
  LiveMap(const ElevationMap& truth, const LiveMappingOptions& options,
          const Eigen::Isometry3d& true_base, std::uint64_t seed, double footprint_radius_m = 0.0);

  /// The robot moved to `true_base` (call every control step, so the odometry integrates it).
  void move(const Eigen::Isometry3d& true_base) { odometry_.step(true_base); }
  /// The odometry's estimate of the base, the pose planner, controller and mapper work with.
  const Eigen::Isometry3d& estimate() const { return odometry_.estimate(); }
  /// Planar pose of the estimate.
  Pose2 estimatedPose() const;

  /// One scan from the true camera pose, fused at the estimated one; returns the map to plan
  /// and control on (fused or raw, as the options say).
  const ElevationMap& update(const Eigen::Isometry3d& true_base);
  /// The map of the last update.
  const ElevationMap& current() const { return *current_; }

 private:
  const ElevationMap& truth_;
  LiveMappingOptions options_;
  DepthCamera camera_;
  ElevationMapper mapper_;
  OdometrySimulator odometry_;
  RandomEngine camera_rng_;
  Eigen::Isometry3d mount_;
  ElevationMap raw_;
  const ElevationMap* current_ = nullptr;
};

}  // namespace terranav
