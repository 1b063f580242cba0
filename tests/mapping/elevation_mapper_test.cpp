// ElevationMapper: closed-form Kalman fusion, the outlier rules, what is skipped and counted,
// motion variance, the footprint fill, and parameter checks.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"
#include "test_support.hpp"

namespace terranav {
namespace {

TEST(ElevationMapper, FusesTwoMeasurementsLikeAKalmanFilter) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};  // sigma 1 cm at every range
  ElevationMapper mapper(smallGrid(), p);
  EXPECT_FALSE(mapper.map().isKnown(3, 4));
  EXPECT_EQ(mapper.integrate(onePoint(0.35, 0.45, 0.20, 1.0)).initialised, 1);
  EXPECT_NEAR(mapper.map().at(3, 4), 0.20, 1e-6);
  EXPECT_NEAR(mapper.map().variance()(3, 4), 1e-4, 1e-9);
  // Second measurement of the same variance, 1.4 sigma (of the innovation) away: the mean.
  EXPECT_EQ(mapper.integrate(onePoint(0.31, 0.42, 0.22, 1.0)).fused, 1);
  EXPECT_NEAR(mapper.map().at(3, 4), 0.21, 1e-6);
  EXPECT_NEAR(mapper.map().variance()(3, 4), 0.5e-4, 1e-9);
  // n equal-variance measurements leave variance sigma^2 / n.
  for (int k = 0; k < 8; ++k) mapper.integrate(onePoint(0.35, 0.45, 0.21, 1.0));
  EXPECT_NEAR(mapper.map().variance()(3, 4), 1e-4 / 10, 1e-9);
  EXPECT_EQ(mapper.map().knownCount(), 1);
}

TEST(ElevationMapper, ScatterBeyondTheNoiseIsReliefInsideTheCell) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};  // sigma 1 cm: every point below passes the Mahalanobis test
  ElevationMapper mapper(smallGrid(), p);
  // 40 points alternating 1.5 cm above and below 0.1 m: their scatter, 2.25e-4 m^2, is
  // 1.25e-4 more than their noise explains.
  for (int k = 0; k < 40; ++k)
    EXPECT_EQ(mapper.integrate(onePoint(0.35, 0.45, k % 2 ? 0.115 : 0.085, 1.0)).replaced, 0);
  const double kalman = mapper.raw().map.variance()(3, 4);
  EXPECT_NEAR(kalman, 1e-4 / 40, 1e-7);
  EXPECT_NEAR(mapper.map().variance()(3, 4) - kalman, 1.25e-4, 0.15e-4);
  // The fusion starts from the same variance (a lone cell: nothing else to mix).
  EXPECT_NEAR(mapper.fuse().map.variance()(3, 4), mapper.map().variance()(3, 4), 1e-9);
  // A point 0.4 m above replaces the estimate: two surfaces d = 0.4 m apart, relief
  // (d / 2)^2; the scatter starts afresh.
  const double h = mapper.map().at(3, 4);
  EXPECT_EQ(mapper.integrate(onePoint(0.35, 0.45, 0.5, 1.0)).replaced, 1);
  const double up = (0.5 - h) / 2.0;
  EXPECT_NEAR(mapper.map().variance()(3, 4), 1e-4 + up * up, 1e-7);
  // A point 0.6 m below is dropped but widens the relief to (0.3 m)^2.
  EXPECT_EQ(mapper.integrate(onePoint(0.35, 0.45, -0.1, 1.0)).dropped_below, 1);
  EXPECT_NEAR(mapper.map().at(3, 4), 0.5, 1e-6);
  EXPECT_NEAR(mapper.map().variance()(3, 4), 1e-4 + 0.09, 1e-6);
}

TEST(ElevationMapper, PureNoiseKeepsTheVariancesCalibrated) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  const GridGeometry grid = smallGrid(20, 20);
  ElevationMapper mapper(grid, p);
  RandomEngine rng(7);
  Eigen::ArrayXf noise(50);
  // 50 points of N(0.1 m, 1 cm) into each of 400 cells: relief terms that fired too often on
  // noise (the chi-square test on about 1 % of cells, a point past the gate on about 13 %)
  // would push the coverage of the truth towards 100 %.
  for (int iy = 0; iy < grid.size_y; ++iy)
    for (int ix = 0; ix < grid.size_x; ++ix) {
      rng.fillNormal(noise);
      for (int k = 0; k < noise.size(); ++k)
        mapper.integrate(onePoint(0.1 * ix + 0.05, 0.1 * iy + 0.05, 0.1 + 0.01 * noise(k), 1.0));
    }
  const ElevationMap& map = mapper.map();
  int inside = 0;
  for (int iy = 0; iy < grid.size_y; ++iy)
    for (int ix = 0; ix < grid.size_x; ++ix)
      inside += std::abs(map.at(ix, iy) - 0.1) <= 2.0 * std::sqrt(map.variance()(ix, iy));
  EXPECT_GE(inside, 0.92 * 400);
  EXPECT_LE(inside, 0.98 * 400);
}

TEST(ElevationMapper, FartherPointsWeighLess) {
  ElevationMapperParams p;
  p.noise = {0.002, 0.01};
  ElevationMapper mapper(smallGrid(), p);
  mapper.integrate(onePoint(0.55, 0.55, 0.0, 0.5));   // sigma 4.5 mm
  mapper.integrate(onePoint(0.55, 0.55, 0.03, 2.0));  // sigma 4.2 cm
  const double v1 = std::pow(0.002 + 0.01 * 0.25, 2), v2 = std::pow(0.002 + 0.01 * 4.0, 2);
  EXPECT_NEAR(mapper.map().at(5, 5), 0.03 * v1 / (v1 + v2), 1e-6);
}

TEST(ElevationMapper, KeepsTheTopSurfaceAndDropsPointsClearlyBelow) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  ElevationMapper mapper(smallGrid(), p);
  mapper.integrate(onePoint(1.05, 0.55, 0.0, 1.0));
  // 30 cm above: something stands there now.
  const IntegrationSummary up = mapper.integrate(onePoint(1.05, 0.55, 0.30, 1.0));
  EXPECT_EQ(up.replaced, 1);
  EXPECT_NEAR(mapper.map().at(10, 5), 0.30, 1e-6);
  // The Kalman variance is the new point's; the cell has seen two surfaces 30 cm apart.
  EXPECT_NEAR(mapper.raw().map.variance()(10, 5), 1e-4, 1e-9);
  EXPECT_NEAR(mapper.map().variance()(10, 5), 1e-4 + 0.15 * 0.15, 1e-7);
  // 30 cm below the box top: seen through a gap, ignored.
  const IntegrationSummary down = mapper.integrate(onePoint(1.05, 0.55, 0.0, 1.0));
  EXPECT_EQ(down.dropped_below, 1);
  EXPECT_NEAR(mapper.map().at(10, 5), 0.30, 1e-6);
}

TEST(ElevationMapper, SkipsAndCountsInvalidFarAndOffMapPoints) {
  ElevationMapper mapper(smallGrid());
  PointCloud c;
  c.origin = Eigen::Vector3d(1.0, 0.5, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.points.resize(3, 6);
  c.points.col(0) << nan, 0.5f, 0.0f;
  c.points.col(1) << 1.0f, 0.5f, std::numeric_limits<float>::infinity();
  c.points.col(2) << 1.0f, 0.5f, 0.95f;   // 5 cm from the sensor: under min_range_m
  c.points.col(3) << 1.0f, 0.5f, -9.0f;   // 10 m: beyond max_range_m
  c.points.col(4) << -0.5f, 0.5f, 0.0f;   // off the map
  c.points.col(5) << 1.02f, 0.47f, 0.0f;  // the one good point
  const IntegrationSummary s = mapper.integrate(c);
  EXPECT_EQ(s.points, 6);
  EXPECT_EQ(s.invalid, 2);
  EXPECT_EQ(s.out_of_range, 2);
  EXPECT_EQ(s.off_map, 1);
  EXPECT_EQ(s.initialised, 1);
  EXPECT_EQ(mapper.map().knownCount(), 1);
  EXPECT_TRUE(mapper.map().isKnown(10, 4));
  EXPECT_NE(s.toString().find("2 invalid"), std::string::npos) << s.toString();

  const IntegrationSummary empty = mapper.integrate(PointCloud{});
  EXPECT_EQ(empty.points, 0);
  EXPECT_EQ(mapper.map().knownCount(), 1);
}

TEST(ElevationMapper, MotionVarianceGrowsKnownCellsUpToTheCap) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  p.max_variance_m2 = 0.01;
  ElevationMapper mapper(smallGrid(), p);
  mapper.integrate(onePoint(0.15, 0.15, 0.1, 1.0));
  mapper.addMotionVariance(0.002);
  EXPECT_NEAR(mapper.map().variance()(1, 1), 1e-4 + 0.002, 1e-8);
  EXPECT_EQ(mapper.map().variance()(2, 2), 0.0f);  // unknown cells stay as they are
  for (int k = 0; k < 10; ++k) mapper.addMotionVariance(0.002);
  EXPECT_NEAR(mapper.map().variance()(1, 1), 0.01, 1e-8);
  EXPECT_THROW(mapper.addMotionVariance(-1.0), InputError);
}

// A base pose standing on the plane z = c + a x + b y at (x, y), heading yaw: origin on the
// plane, z axis along the plane's normal.
Eigen::Isometry3d baseOnPlane(double a, double b, double c, double x, double y, double yaw) {
  const Eigen::Vector3d n = Eigen::Vector3d(-a, -b, 1.0).normalized();
  const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
  const Eigen::Vector3d forward = (heading - heading.dot(n) * n).normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = forward;
  pose.linear().col(1) = n.cross(forward);
  pose.linear().col(2) = n;
  pose.translation() = Eigen::Vector3d(x, y, c + a * x + b * y);
  return pose;
}

TEST(ElevationMapper, FootprintFillIsExactOnATiltedPlane) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 40;  // 2 m x 2 m
  ElevationMapper mapper(g);
  const double a = 0.2, b = -0.1, c = 0.3;  // about 12.6 degrees of slope
  const Eigen::Vector2d o(1.02, 0.97);
  const long filled = mapper.fillFootprint(baseOnPlane(a, b, c, o.x(), o.y(), 0.7));
  long inside = 0;
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      if ((p - o).norm() <= 0.4) {  // the start-up radius
        ++inside;
        ASSERT_TRUE(mapper.map().isKnown(ix, iy)) << ix << "," << iy;
        EXPECT_NEAR(mapper.map().at(ix, iy), c + a * p.x() + b * p.y(), 1e-6);
        EXPECT_FLOAT_EQ(mapper.map().variance()(ix, iy), 0.0025f);
        EXPECT_EQ(mapper.raw().source(ix, iy), static_cast<std::uint8_t>(CellSource::kFilled));
      } else {
        EXPECT_FALSE(mapper.map().isKnown(ix, iy)) << ix << "," << iy;
      }
    }
  EXPECT_EQ(filled, inside);
  EXPECT_GT(inside, 180);  // pi (0.4 / 0.05)^2 = 201 cells
  // Later fills use the smaller radius and leave known cells alone.
  const Eigen::Vector2d o2 = o + Eigen::Vector2d(0.5, 0.0);
  long expected = 0;
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      if ((p - o2).norm() <= 0.25 && (p - o).norm() > 0.4) ++expected;
    }
  EXPECT_EQ(mapper.fillFootprint(baseOnPlane(a, b, c, o2.x(), o2.y(), -2.0)), expected);
  EXPECT_GT(expected, 0);
}

TEST(ElevationMapper, FilledCellsGiveWayToRealMeasurements) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  ElevationMapper mapper(smallGrid(), p);
  // The robot stands on a plane 0.3 m up: its footprint is filled at 0.3 m.
  ASSERT_GT(mapper.fillFootprint(baseOnPlane(0.0, 0.0, 0.3, 0.55, 0.55, 0.0)), 0);
  ASSERT_NEAR(mapper.map().at(5, 5), 0.3, 1e-6);
  // A point 30 cm below, far outside the fill's 5 cm sigma but measured: it replaces the fill.
  IntegrationSummary s = mapper.integrate(onePoint(0.55, 0.55, 0.0, 1.0));
  EXPECT_EQ(s.initialised, 1);
  EXPECT_NEAR(mapper.map().at(5, 5), 0.0, 1e-6);
  EXPECT_NEAR(mapper.map().variance()(5, 5), 1e-4, 1e-9);
  EXPECT_EQ(mapper.raw().source(5, 5), static_cast<std::uint8_t>(CellSource::kMeasured));
  // From then on the cell is an ordinary measured one: a later fill does not touch it.
  mapper.fillFootprint(baseOnPlane(0.0, 0.0, 0.3, 0.55, 0.55, 0.0));
  EXPECT_NEAR(mapper.map().at(5, 5), 0.0, 1e-6);
  s = mapper.integrate(onePoint(0.55, 0.55, 0.01, 1.0));
  EXPECT_EQ(s.fused, 1);

  p.footprint_fill.enabled = false;
  ElevationMapper off(smallGrid(), p);
  EXPECT_EQ(off.fillFootprint(baseOnPlane(0.0, 0.0, 0.3, 0.55, 0.55, 0.0)), 0);
  EXPECT_EQ(off.map().knownCount(), 0);
  EXPECT_THROW(off.fillFootprint(baseOnPlane(0.0, 0.0, 0.3, 0.55, 0.55, 0.0) *
                                 Eigen::AngleAxisd(1.5, Eigen::Vector3d::UnitX())),
               InputError);
}

// A camera at (1, 0.5, 1), turned 0.3 rad left and pitched 0.6 rad down, sees one point at
// p (camera frame). Its height variance is the noise model's J_S Sigma_S J_S^T plus the pose
// part J Sigma J^T, J = (0, 0, 1, a_y, -a_x, 0) with a = R p, written out here term by term.
TEST(ElevationMapper, PoseCovarianceRaisesAPointsVarianceAsPropagatedByHand) {
  ElevationMapperParams p;
  p.noise = DepthNoiseModel::preset(DepthNoiseKind::kActiveStereo);
  const Eigen::Isometry3d sensor = DepthCamera::mountedPose({1.0, 0.5, 1.0}, 0.3, 0.6);
  PointCloud cloud;
  cloud.points.resize(3, 1);
  cloud.points.col(0) = Eigen::Vector3f(1.2f, 0.1f, -0.2f);
  const Eigen::Vector3d q = cloud.points.col(0).cast<double>();
  const Eigen::Vector3d a = sensor.linear() * q;
  const Eigen::Vector3d point = sensor * q;
  const auto cell = smallGrid().cellAt(point.head<2>());
  ASSERT_TRUE(cell.has_value());
  const double var_sensor = p.noise.heightVariance(q, sensor.linear());

  PoseCovariance cov = PoseCovariance::Zero();
  cov(0, 0) = cov(1, 1) = 0.04;  // horizontal position: no effect on a height
  cov(5, 5) = 0.01;              // yaw: none either
  ElevationMapper unmoved(smallGrid(), p);
  unmoved.integrate(cloud, sensor, cov);
  EXPECT_NEAR(unmoved.map().variance()(cell->ix, cell->iy), var_sensor, 1e-9);
  EXPECT_NEAR(unmoved.map().at(cell->ix, cell->iy), point.z(), 1e-6);

  const double var_z = 1e-4, var_roll = 4e-4, var_pitch = 9e-4;
  const double cov_roll_pitch = 1e-4, cov_z_roll = -5e-5, cov_z_pitch = 2e-5;
  cov(2, 2) = var_z;
  cov(3, 3) = var_roll;
  cov(4, 4) = var_pitch;
  cov(3, 4) = cov(4, 3) = cov_roll_pitch;
  cov(2, 3) = cov(3, 2) = cov_z_roll;
  cov(2, 4) = cov(4, 2) = cov_z_pitch;
  const double by_hand = var_sensor + var_z + a.y() * a.y() * var_roll + a.x() * a.x() * var_pitch -
                         2.0 * a.x() * a.y() * cov_roll_pitch + 2.0 * a.y() * cov_z_roll -
                         2.0 * a.x() * cov_z_pitch;
  ElevationMapper mapper(smallGrid(), p);
  const IntegrationSummary s = mapper.integrate(cloud, sensor, cov);
  EXPECT_EQ(s.initialised, 1);
  EXPECT_NEAR(mapper.map().variance()(cell->ix, cell->iy), by_hand, 1e-9);
  EXPECT_GT(by_hand, 2.0 * var_sensor);  // the pose dominates at this lever arm
}

TEST(ElevationMapper, SensorFrameCloudsSkipWhatTheyCannotUse) {
  ElevationMapperParams p;
  p.noise = DepthNoiseModel::preset(DepthNoiseKind::kStructuredLight);
  ElevationMapper mapper(smallGrid(), p);
  const Eigen::Isometry3d sensor = DepthCamera::mountedPose({1.0, 0.5, 1.0}, 0.0, 0.6);
  PointCloud c;
  c.points.resize(3, 4);
  c.points.col(0) << std::nanf(""), 0.0f, 0.0f;
  c.points.col(1) << -1.0f, 0.0f, -0.5f;  // behind the camera
  c.points.col(2) << 9.0f, 0.0f, 0.0f;    // beyond max_range_m
  c.points.col(3) << 1.0f, 0.0f, -0.5f;
  const IntegrationSummary s = mapper.integrate(c, sensor, PoseCovariance::Zero());
  EXPECT_EQ(s.invalid, 2);
  EXPECT_EQ(s.out_of_range, 1);
  EXPECT_EQ(s.initialised, 1);
  EXPECT_THROW(mapper.integrate(c, sensor, PoseCovariance::Constant(std::nan(""))), InputError);
}

TEST(ElevationMapper, RejectsImpossibleParametersNamingTheKey) {
  const auto message = [](ElevationMapperParams p) {
    try {
      ElevationMapper mapper(smallGrid(), p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ElevationMapperParams p;
  p.max_range_m = 0.05;
  EXPECT_NE(message(p).find("max_range_m"), std::string::npos) << message(p);
  p = {};
  p.noise.sigma_min_m = std::nan("");
  EXPECT_NE(message(p).find("noise.sigma_min_m"), std::string::npos) << message(p);
  p = {};
  p.mahalanobis_threshold = 0.0;
  EXPECT_NE(message(p).find("mahalanobis_threshold"), std::string::npos) << message(p);
  p = {};
  p.footprint_fill.radius_m = -0.1;
  EXPECT_NE(message(p).find("footprint_fill.radius_m"), std::string::npos) << message(p);
  GridGeometry bad = smallGrid();
  bad.resolution = -1.0;
  EXPECT_THROW(ElevationMapper mapper(bad), InputError);
}

TEST(ElevationMapper, ReadsItsParametersFromYamlStrictly) {
  const auto dir = std::filesystem::temp_directory_path() / "terranav_mapper_params_test";
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    const std::string path = (dir / name).string();
    std::ofstream(path) << text;
    return path;
  };
  const ElevationMapperParams p = loadElevationMapperParams(
      write("good.yaml",
            "noise: {sigma_min_m: 0.004, sigma_per_m2: 0.0}\nmax_range_m: 8\n"
            "footprint_fill: {startup_radius_m: 0.5, radius_m: 0.3}\n"));
  EXPECT_DOUBLE_EQ(p.noise.sigma_min_m, 0.004);
  EXPECT_DOUBLE_EQ(p.noise.sigma_per_m2, 0.0);
  EXPECT_DOUBLE_EQ(p.max_range_m, 8.0);
  EXPECT_DOUBLE_EQ(p.footprint_fill.startup_radius_m, 0.5);
  EXPECT_DOUBLE_EQ(p.footprint_fill.radius_m, 0.3);
  EXPECT_TRUE(p.footprint_fill.enabled);
  EXPECT_DOUBLE_EQ(p.mahalanobis_threshold, ElevationMapperParams{}.mahalanobis_threshold);
  const auto message = [&](const std::string& name, const std::string& text) {
    try {
      loadElevationMapperParams(write(name, text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = message("unknown.yaml", "max_rnage_m: 8\n");
  EXPECT_NE(unknown.find("unknown.yaml"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("max_rnage_m"), std::string::npos) << unknown;
  const std::string bad = message("bad.yaml", "mahalanobis_threshold: -1\n");
  EXPECT_NE(bad.find("bad.yaml"), std::string::npos) << bad;
  EXPECT_NE(bad.find("mahalanobis_threshold"), std::string::npos) << bad;
  EXPECT_NE(bad.find("-1"), std::string::npos) << bad;
  const std::string model = message("model.yaml", "noise: {model: stereo}\n");
  EXPECT_NE(model.find("noise.model"), std::string::npos) << model;
  EXPECT_NE(model.find("active_stereo"), std::string::npos) << model;
  const std::string fill = message("fill.yaml", "footprint_fill: {radius: 0.3}\n");
  EXPECT_NE(fill.find("radius"), std::string::npos) << fill;
}

}  // namespace
}  // namespace terranav
