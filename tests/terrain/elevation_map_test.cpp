#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {
namespace {

ElevationMap tiltedPlane(double a, double b) {
  GridGeometry g;
  g.origin = {-1.0, -0.5};
  g.resolution = 0.1;
  g.size_x = 20;
  g.size_y = 10;
  ElevationMap map(g);
  for (int ix = 0; ix < g.size_x; ++ix)
    for (int iy = 0; iy < g.size_y; ++iy) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      map.at(ix, iy) = static_cast<float>(a * p.x() + b * p.y());
    }
  return map;
}

TEST(ElevationMap, BilinearIsExactOnAPlane) {
  const auto map = tiltedPlane(0.3, -0.2);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.03, 0.07), Eigen::Vector2d(-0.61, 0.33)}) {
    ASSERT_TRUE(map.heightAt(p).has_value());
    EXPECT_NEAR(*map.heightAt(p), 0.3 * p.x() - 0.2 * p.y(), 1e-5);
  }
  EXPECT_FALSE(map.heightAt({5.0, 0.0}).has_value());
}

TEST(ElevationMap, TheSurfacesGradientIsThePlanesAndZeroAlongAClampedBorder) {
  const auto map = tiltedPlane(0.3, -0.2);
  const auto inside = map.surfaceAt({0.03, 0.07});
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->height, *map.heightAt({0.03, 0.07}), 1e-12);
  EXPECT_NEAR(inside->gradient.x(), 0.3, 1e-5);
  EXPECT_NEAR(inside->gradient.y(), -0.2, 1e-5);
  // Beyond the outermost row of centres (y > 0.45) the height is clamped: no slope along y.
  const auto border = map.surfaceAt({0.03, 0.48});
  ASSERT_TRUE(border.has_value());
  EXPECT_NEAR(border->gradient.x(), 0.3, 1e-5);
  EXPECT_EQ(border->gradient.y(), 0.0);
  EXPECT_FALSE(map.surfaceAt({5.0, 0.0}).has_value());
}

TEST(ElevationMap, UnknownCellsAreReported) {
  auto map = tiltedPlane(0.0, 0.0);
  map.at(10, 5) = NAN;
  const Eigen::Vector2d centre = map.geometry().cellCenter({10, 5});
  EXPECT_FALSE(map.heightAt(centre).has_value());
  EXPECT_FALSE(map.cellHeightAt(centre).has_value());
  EXPECT_EQ(map.knownCount(), 199);
  EXPECT_TRUE(map.heightAt(map.geometry().cellCenter({2, 2})).has_value());
}

TEST(ElevationMap, SubmapKeepsWorldCoordinates) {
  const auto map = tiltedPlane(1.0, 2.0);
  const auto sub = map.submap(5, 2, 4, 100);  // clipped in y
  EXPECT_EQ(sub.sizeX(), 4);
  EXPECT_EQ(sub.sizeY(), 8);
  const Eigen::Vector2d p = sub.geometry().cellCenter({1, 1});
  EXPECT_NEAR(sub.at(1, 1), map.at(6, 3), 0.0);
  EXPECT_NEAR(*sub.cellHeightAt(p), p.x() + 2.0 * p.y(), 1e-5);
  const auto box = map.submap(Eigen::Vector2d(-0.2, -0.2), Eigen::Vector2d(0.2, 0.2));
  EXPECT_EQ(box.sizeX(), 4);
  EXPECT_EQ(box.sizeY(), 4);
  const auto range = map.heightRange();
  ASSERT_TRUE(range.has_value());
  EXPECT_LT(range->first, range->second);
}

TEST(ElevationMap, SetOriginMovesTheFrameNotTheCells) {
  auto map = tiltedPlane(1.0, 0.0);
  const float before = map.at(3, 4);
  const float* data = map.elevation().data();
  map.setOrigin({2.0, 3.0});
  EXPECT_EQ(map.geometry().origin, Eigen::Vector2d(2.0, 3.0));
  EXPECT_EQ(map.at(3, 4), before);
  EXPECT_EQ(map.elevation().data(), data);
  EXPECT_EQ(*map.cellHeightAt({2.35, 3.45}), before);
  EXPECT_THROW(map.setOrigin({std::nan(""), 0.0}), InputError);
  EXPECT_EQ(map.geometry().origin, Eigen::Vector2d(2.0, 3.0));
}

TEST(ElevationMap, RejectsMismatchedLayer) {
  GridGeometry g;
  g.size_x = 3;
  g.size_y = 2;
  EXPECT_THROW(ElevationMap(g, Eigen::MatrixXf::Zero(2, 3)), InputError);
}

}  // namespace
}  // namespace terranav
