// ElevationMapper: closed-form Kalman fusion, the outlier rules, what is skipped and counted,
// motion variance, and parameter checks.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/mapping/elevation_mapper.hpp"

namespace terranav {
namespace {

GridGeometry geometry() {
  GridGeometry g;
  g.resolution = 0.1;
  g.size_x = 20;
  g.size_y = 10;
  return g;  // 2 m x 1 m from the origin
}

// A cloud of one point at (x, y, z) seen from straight above at height z + range.
PointCloud onePoint(double x, double y, double z, double range) {
  PointCloud c;
  c.points.resize(3, 1);
  c.points.col(0) = Eigen::Vector3f(x, y, z);
  c.origin = Eigen::Vector3d(x, y, z + range);
  return c;
}

TEST(ElevationMapper, FusesTwoMeasurementsLikeAKalmanFilter) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};  // sigma 1 cm at every range
  ElevationMapper mapper(geometry(), p);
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

TEST(ElevationMapper, FartherPointsWeighLess) {
  ElevationMapperParams p;
  p.noise = {0.002, 0.01};
  ElevationMapper mapper(geometry(), p);
  mapper.integrate(onePoint(0.55, 0.55, 0.0, 0.5));   // sigma 4.5 mm
  mapper.integrate(onePoint(0.55, 0.55, 0.03, 2.0));  // sigma 4.2 cm
  const double v1 = std::pow(0.002 + 0.01 * 0.25, 2), v2 = std::pow(0.002 + 0.01 * 4.0, 2);
  EXPECT_NEAR(mapper.map().at(5, 5), 0.03 * v1 / (v1 + v2), 1e-6);
}

TEST(ElevationMapper, KeepsTheTopSurfaceAndDropsPointsClearlyBelow) {
  ElevationMapperParams p;
  p.noise = {0.01, 0.0};
  ElevationMapper mapper(geometry(), p);
  mapper.integrate(onePoint(1.05, 0.55, 0.0, 1.0));
  // 30 cm above: something stands there now.
  const IntegrationSummary up = mapper.integrate(onePoint(1.05, 0.55, 0.30, 1.0));
  EXPECT_EQ(up.replaced, 1);
  EXPECT_NEAR(mapper.map().at(10, 5), 0.30, 1e-6);
  EXPECT_NEAR(mapper.map().variance()(10, 5), 1e-4, 1e-9);
  // 30 cm below the box top: seen through a gap, ignored.
  const IntegrationSummary down = mapper.integrate(onePoint(1.05, 0.55, 0.0, 1.0));
  EXPECT_EQ(down.dropped_below, 1);
  EXPECT_NEAR(mapper.map().at(10, 5), 0.30, 1e-6);
}

TEST(ElevationMapper, SkipsAndCountsInvalidFarAndOffMapPoints) {
  ElevationMapper mapper(geometry());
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
  ElevationMapper mapper(geometry(), p);
  mapper.integrate(onePoint(0.15, 0.15, 0.1, 1.0));
  mapper.addMotionVariance(0.002);
  EXPECT_NEAR(mapper.map().variance()(1, 1), 1e-4 + 0.002, 1e-8);
  EXPECT_EQ(mapper.map().variance()(2, 2), 0.0f);  // unknown cells stay as they are
  for (int k = 0; k < 10; ++k) mapper.addMotionVariance(0.002);
  EXPECT_NEAR(mapper.map().variance()(1, 1), 0.01, 1e-8);
  EXPECT_THROW(mapper.addMotionVariance(-1.0), InputError);
}

TEST(ElevationMapper, RejectsImpossibleParametersNamingTheKey) {
  const auto message = [](ElevationMapperParams p) {
    try {
      ElevationMapper mapper(geometry(), p);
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
  GridGeometry bad = geometry();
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
      write("good.yaml", "noise: {sigma_min_m: 0.004, sigma_per_m2: 0.0}\nmax_range_m: 8\n"));
  EXPECT_DOUBLE_EQ(p.noise.sigma_min_m, 0.004);
  EXPECT_DOUBLE_EQ(p.noise.sigma_per_m2, 0.0);
  EXPECT_DOUBLE_EQ(p.max_range_m, 8.0);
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
}

}  // namespace
}  // namespace terranav
