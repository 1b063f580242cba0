// Camera and mapper together: a robot's camera scanning a rolling terrain with a box on it from
// a few poses rebuilds the heights it saw to within the sensor noise, and the variance layer
// says where it is less sure.

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "terranav/mapping/depth_camera.hpp"
#include "terranav/mapping/elevation_mapper.hpp"

namespace terranav {
namespace {

ElevationMap rollingTerrainWithBox() {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 160;  // 8 m x 8 m
  ElevationMap map(g);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      map.at(ix, iy) = static_cast<float>(0.08 * std::sin(1.3 * c.x()) * std::cos(0.9 * c.y()));
    }
  for (int iy = 90; iy < 100; ++iy)  // a 0.5 m x 0.5 m box, 0.25 m high, at (5.0, 4.75)
    for (int ix = 95; ix < 105; ++ix) map.at(ix, iy) += 0.25f;
  return map;
}

TEST(Mapping, RebuildsTheTerrainACameraSawWithinItsNoise) {
  const ElevationMap truth = rollingTerrainWithBox();
  const DepthCamera camera;  // default noise: 2 mm + 1.5 mm per m^2 of range
  ElevationMapper mapper(truth.geometry());
  RandomEngine rng(3);
  for (int k = 0; k < 5; ++k) {  // the robot drives along y = 4 towards the box
    const Eigen::Isometry3d pose = DepthCamera::mountedPose({1.0 + 0.5 * k, 4.0, 0.6}, 0.0, 0.5);
    const IntegrationSummary s = mapper.integrate(camera.capture(truth, pose, rng));
    EXPECT_GT(s.fused + s.initialised, s.points / 2) << s.toString();
    mapper.addMotionVariance(1e-6);
  }
  const ElevationMap& map = mapper.map();
  long known = 0;
  double sum2 = 0.0;
  for (int iy = 0; iy < map.sizeY(); ++iy)
    for (int ix = 0; ix < map.sizeX(); ++ix) {
      if (!map.isKnown(ix, iy)) continue;
      ++known;
      sum2 += std::pow(map.at(ix, iy) - truth.at(ix, iy), 2);
    }
  ASSERT_GT(known, 2000);  // the camera saw a good part of the strip ahead
  // A cell's height is its points' heights, which scatter within the cell by the local slope.
  EXPECT_LT(std::sqrt(sum2 / known), 0.02);
  // The box top is in the map at its height (its edge cells are excluded: where the camera saw
  // only their wall, they hold the top of what it saw).
  long box_known = 0;
  for (int iy = 91; iy < 99; ++iy)
    for (int ix = 96; ix < 104; ++ix)
      if (map.isKnown(ix, iy)) {
        ++box_known;
        EXPECT_NEAR(map.at(ix, iy), truth.at(ix, iy), 0.02) << ix << "," << iy;
      }
  EXPECT_GT(box_known, 10);
  // Close cells were seen at short range and more often: less variance than far ones.
  const auto meanVariance = [&](int ix0, int ix1) {
    double sum = 0.0;
    long n = 0;
    for (int iy = 70; iy < 90; ++iy)
      for (int ix = ix0; ix < ix1; ++ix)
        if (map.isKnown(ix, iy)) {
          sum += map.variance()(ix, iy);
          ++n;
        }
    EXPECT_GT(n, 20) << "cells " << ix0 << "-" << ix1;
    return sum / std::max(n, 1L);
  };
  EXPECT_LT(meanVariance(70, 80), meanVariance(110, 120));
  // The ground just behind the box (as seen from the drive along y = 4) stays unknown, while
  // the same patch mirrored across y = 4, with no box in front, was seen.
  long behind = 0, mirrored = 0;
  for (int iy = 97; iy < 100; ++iy)
    for (int ix = 107; ix < 111; ++ix) {
      behind += map.isKnown(ix, iy);
      mirrored += map.isKnown(ix, 159 - iy);
    }
  EXPECT_EQ(behind, 0);
  EXPECT_GT(mirrored, 0);
}

}  // namespace
}  // namespace terranav
