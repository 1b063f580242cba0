// The robot-centric map (ElevationMapper::moveTo, a circular buffer), the motion update
// (predictMotion) and the simulated odometry: a moved window keeps the overlapping cells'
// values without copying them, the yaw uncertainty swings far cells more than near ones, and
// the same seed gives the same estimates and the same map.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "terranav/mapping/odometry.hpp"
#include "test_support.hpp"

namespace terranav {
namespace {

// 2 m x 1.6 m from the origin.
GridGeometry window() { return smallGrid(20, 16); }

// Every cell measured once with a height that says where it is: 0.01 x + 0.1 y (world).
void measureAll(ElevationMapper& mapper) {
  const GridGeometry& g = mapper.geometry();
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      mapper.integrate(onePoint(c.x(), c.y(), 0.01 * c.x() + 0.1 * c.y()));
    }
}

TEST(RobotCentricMap, AMovedWindowKeepsTheOverlappingCells) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  p.robot_centric = true;
  ElevationMapper mapper(window(), p);
  measureAll(mapper);
  const float* storage = mapper.raw().map.elevation().data();
  // The robot drives 0.43 m along +x and 0.27 m along -y: the window follows by whole cells.
  ASSERT_TRUE(mapper.moveTo({1.0 + 0.43, 0.8 - 0.27}));
  EXPECT_EQ(mapper.raw().map.elevation().data(), storage);  // the same buffer, no copy
  EXPECT_NEAR(mapper.geometry().origin.x(), 0.4, 1e-12);
  EXPECT_NEAR(mapper.geometry().origin.y(), -0.3, 1e-12);
  // Overlap: every cell that was in both windows keeps its height and variance; new cells are
  // unknown. Checked through fuse() (window order from the circular storage) ...
  const FusedElevationMap& fused = mapper.fuse();
  const GridGeometry& g = mapper.geometry();
  long overlap = 0;
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      const bool was_inside = c.x() < 2.0 && c.y() > 0.0;
      ASSERT_EQ(fused.map.isKnown(ix, iy), was_inside) << ix << "," << iy;
      if (was_inside) {
        ++overlap;
        // The ellipse's neighbours of a plane average back to the plane.
        if (ix > 0 && ix + 1 < 16 && iy > 3 && iy + 1 < g.size_y) {  // inside the overlap
          EXPECT_NEAR(fused.map.at(ix, iy), 0.01 * c.x() + 0.1 * c.y(), 1e-5) << ix << "," << iy;
        }
      }
    }
  EXPECT_EQ(overlap, 16 * 13);
  // ... and through map(), which reorders the storage into window order.
  const ElevationMap& raw = mapper.map();
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (c.x() < 2.0 && c.y() > 0.0) {
        EXPECT_NEAR(raw.at(ix, iy), 0.01 * c.x() + 0.1 * c.y(), 1e-6) << ix << "," << iy;
        EXPECT_NEAR(raw.variance()(ix, iy), 1e-4, 1e-9);
      }
    }
  EXPECT_EQ(mapper.raw().start.ix, 0);
  // New points land in the moved window at their world position.
  mapper.integrate(onePoint(2.25, -0.25, 0.5));
  EXPECT_NEAR(mapper.map().at(18, 0), 0.5, 1e-6);
  // Moving back by more than the window forgets everything.
  ASSERT_TRUE(mapper.moveTo({-5.0, -5.0}));
  EXPECT_EQ(mapper.map().knownCount(), 0);
}

TEST(RobotCentricMap, AFixedMapDoesNotMove) {
  ElevationMapper mapper(window());
  measureAll(mapper);
  EXPECT_FALSE(mapper.moveTo({5.0, 5.0}));
  EXPECT_EQ(mapper.geometry().origin, Eigen::Vector2d::Zero());
  EXPECT_EQ(mapper.map().knownCount(), 20 * 16);
}

TEST(RobotCentricMap, YawUncertaintySwingsFarCellsMore) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  p.max_horizontal_variance_m2 = 0.01;  // above what this test adds
  ElevationMapper mapper(window(), p);
  measureAll(mapper);
  PoseCovariance c = PoseCovariance::Zero();
  c(0, 0) = 1e-4;                           // 1 cm along x
  c(2, 2) = 4e-4;                           // 2 cm in height
  c(5, 5) = 1e-3;                           // 0.032 rad of yaw
  const Eigen::Vector2d robot(0.05, 0.05);  // the centre of cell (0, 0)
  mapper.predictMotion(robot, c);
  const double min_var = std::pow(0.5 * 0.1, 2);
  const RawElevationLayers& raw = mapper.raw();
  // Cell (0, 0): under the robot, only the translation.
  EXPECT_NEAR(raw.hvar_xx(0, 0), min_var + 1e-4, 1e-9);
  EXPECT_NEAR(raw.hvar_yy(0, 0), min_var, 1e-9);
  // Cell (10, 0), 1 m along +x: yaw moves it along y by 1 m * d psi.
  EXPECT_NEAR(raw.hvar_yy(10, 0), min_var + 1.0 * 1.0 * 1e-3, 1e-8);
  EXPECT_NEAR(raw.hvar_xx(10, 0), min_var + 1e-4, 1e-9);
  // Cell (0, 10), 1 m along +y: along x, and with the x translation.
  EXPECT_NEAR(raw.hvar_xx(0, 10), min_var + 1e-4 + 1e-3, 1e-8);
  // Cell (10, 10): along the diagonal, x and y errors are anti-correlated (-rx ry var_yaw).
  EXPECT_NEAR(raw.hvar_xy(10, 10), -1.0 * 1.0 * 1e-3, 1e-8);
  EXPECT_NEAR(mapper.map().variance()(7, 3), 1e-4 + 4e-4, 1e-9);
  // A new measurement resets a cell's horizontal uncertainty.
  mapper.integrate(onePoint(1.05, 1.05, 0.2));
  EXPECT_NEAR(raw.hvar_xx(10, 10), min_var, 1e-9);
  EXPECT_EQ(raw.hvar_xy(10, 10), 0.0f);
  EXPECT_THROW(mapper.predictMotion(robot, -c), InputError);
}

TEST(SimulatedOdometry, AMountedSensorInheritsTheBasesRotationErrorThroughItsLeverArm) {
  PoseCovariance base = PoseCovariance::Zero();
  base(3, 3) = 1e-4;  // rotation about the map's x axis (roll at yaw 0)
  // A camera 0.5 m above the base swings sideways (along -y for a positive roll), not up.
  const PoseCovariance sensor = sensorPoseCovariance(base, {0.0, 0.0, 0.5});
  EXPECT_NEAR(sensor(1, 1), 0.25 * 1e-4, 1e-15);
  EXPECT_NEAR(sensor(1, 3), -0.5 * 1e-4, 1e-15);
  EXPECT_EQ(sensor(0, 0), 0.0);
  EXPECT_EQ(sensor(2, 2), 0.0);
  EXPECT_EQ(sensor(3, 3), 1e-4);
  // Mounted 0.3 m ahead, the same roll does not move it; a pitch error moves it down.
  base(4, 4) = 4e-4;
  const PoseCovariance ahead = sensorPoseCovariance(base, {0.3, 0.0, 0.0});
  EXPECT_NEAR(ahead(2, 2), 0.09 * 4e-4, 1e-15);
}

// A robot driving a square loop with drifting odometry.
std::vector<Eigen::Isometry3d> loop() {
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k <= 400; ++k) {
    const double s = 0.01 * k;  // 4 m around a 1 m square
    const int side = std::min(3, static_cast<int>(s));
    const double f = s - side;
    const Eigen::Vector2d corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
    const Eigen::Vector2d p = corners[side] + f * (corners[side + 1] - corners[side]);
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(p.x(), p.y(), 0.1 * p.x());
    pose.linear() = Eigen::AngleAxisd(M_PI / 2 * side, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    poses.push_back(pose);
  }
  return poses;
}

TEST(SimulatedOdometry, ExactOdometryIsTheTruthAndDriftIsSeeded) {
  const std::vector<Eigen::Isometry3d> truth = loop();
  OdometrySimulator exact(OdometryParams{}, truth.front(), 1);
  OdometrySimulator a(OdometryParams::drifting(), truth.front(), 7);
  OdometrySimulator b(OdometryParams::drifting(), truth.front(), 7);
  OdometrySimulator c(OdometryParams::drifting(), truth.front(), 8);
  for (std::size_t k = 1; k < truth.size(); ++k) {
    exact.step(truth[k]);
    a.step(truth[k]);
    b.step(truth[k]);
    c.step(truth[k]);
    ASSERT_TRUE(exact.estimate().isApprox(truth[k], 1e-12));
  }
  EXPECT_TRUE(a.estimate().isApprox(b.estimate(), 0.0));
  const double drift = (a.estimate().translation() - truth.back().translation()).norm();
  EXPECT_GT(drift, 0.005);  // 1 % of 4 m and the heading drift: centimetres
  EXPECT_LT(drift, 0.3);
  EXPECT_GT((a.estimate().translation() - c.estimate().translation()).norm(), 1e-6);
  const PoseCovariance m = a.takeMotionCovariance();
  // Random walks over 4 m of driving and 2 pi of turning.
  const OdometryParams d = OdometryParams::drifting();
  EXPECT_NEAR(m(0, 0) + m(1, 1), d.sigma_distance_per_sqrt_m * d.sigma_distance_per_sqrt_m * 4.0,
              1e-9);
  EXPECT_NEAR(m(5, 5),
              std::pow(d.sigma_heading_per_sqrt_m, 2) * 4.0 +
                  std::pow(d.sigma_heading_per_sqrt_rad, 2) * 1.5 * M_PI,
              1e-9);
  EXPECT_EQ(a.takeMotionCovariance(), PoseCovariance::Zero());  // taken
  EXPECT_NEAR(a.attitudeCovariance()(3, 3), std::pow(d.sigma_attitude_rad, 2), 1e-15);
  OdometryParams bad;
  bad.sigma_heading_per_sqrt_m = -1.0;
  EXPECT_THROW(OdometrySimulator(bad, truth.front(), 1), InputError);
}

// Camera scans along a line with drifting odometry: the same seed gives the same map.
TEST(SimulatedOdometry, TheSameSeedGivesTheSameMap) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 100;
  Eigen::MatrixXf z(100, 100);
  for (int iy = 0; iy < 100; ++iy)
    for (int ix = 0; ix < 100; ++ix) z(ix, iy) = 0.05f * std::sin(0.3f * ix + 0.2f * iy);
  const ElevationMap truth(g, z);
  const auto run = [&](std::uint64_t seed) {
    DepthCameraParams cp = DepthCameraParams::paper();
    cp.noise = DepthNoiseModel::preset(DepthNoiseKind::kActiveStereo);
    const DepthCamera camera(cp);
    ElevationMapperParams mp;
    mp.noise = cp.noise;
    ElevationMapper mapper(g, mp);
    RandomEngine rng(seed);
    std::vector<Eigen::Isometry3d> poses;
    for (int k = 0; k <= 20; ++k) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.translation() = Eigen::Vector3d(0.5 + 0.1 * k, 2.5, 0.0);
      poses.push_back(pose);
    }
    OdometrySimulator odometry(OdometryParams::drifting(), poses.front(), seed);
    Eigen::Isometry3d mount = DepthCamera::mountedPose({0.0, 0.0, 0.6}, 0.0, 0.5);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (k > 0) odometry.step(poses[k]);
      if (k % 5 != 0) continue;
      const PointCloud cloud = camera.captureInSensorFrame(truth, poses[k] * mount, rng);
      mapper.predictMotion(odometry.estimate().translation().head<2>(),
                           odometry.takeMotionCovariance());
      mapper.fillFootprint(odometry.estimate());
      mapper.integrate(cloud, odometry.estimate() * mount, odometry.attitudeCovariance());
    }
    return mapper.fuse();
  };
  const FusedElevationMap a = run(5), b = run(5), c = run(6);
  ASSERT_GT(a.map.knownCount(), 1000);
  const auto same = [](const Eigen::MatrixXf& x, const Eigen::MatrixXf& y) {
    return ((x.array() == y.array()) || (x.array().isNaN() && y.array().isNaN())).all();
  };
  EXPECT_TRUE(same(a.map.elevation(), b.map.elevation()));
  EXPECT_TRUE(same(a.lower_bound, b.lower_bound));
  EXPECT_TRUE(a.map.variance() == b.map.variance());
  EXPECT_FALSE(a.map.variance() == c.map.variance());
}

}  // namespace
}  // namespace terranav
