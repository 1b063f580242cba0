// DepthCamera: exact hits on the columns of analytic terrain without noise, the field of view and
// range limits, misses off the map, and determinism for a seed.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/mapping/depth_camera.hpp"

namespace terranav {
namespace {

// 10 m x 10 m at 5 cm; height = slope_x * x.
ElevationMap tiltedPlane(double slope_x) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 200;
  ElevationMap map(g);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      map.at(ix, iy) = static_cast<float>(slope_x * g.cellCenter({ix, iy}).x());
  return map;
}

// Camera at (x, y, z) with the given pitch (positive = looking down), yaw 0.
Eigen::Isometry3d cameraAt(double x, double y, double z, double pitch_down) {
  return DepthCamera::mountedPose({x, y, z}, 0.0, pitch_down);
}

DepthCameraParams exactCamera() {
  DepthCameraParams p;
  p.noise = {0.0, 0.0};
  return p;
}

TEST(DepthCamera, HitsATiltedPlaneExactlyWithoutNoise) {
  const ElevationMap map = tiltedPlane(0.1);
  const DepthCamera camera(exactCamera());
  RandomEngine rng(1);
  const PointCloud cloud = camera.capture(map, cameraAt(2.0, 5.0, 1.0, 0.6), rng);
  ASSERT_GT(cloud.size(), 0.9 * 80 * 60);  // looking down at the plane: nearly every ray hits
  long on_tops = 0;
  for (long i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3d p = cloud.points.col(i).cast<double>();
    // On its cell's column: the flat top, or the wall down to the next lower cell (one
    // 5 cm step of a 0.1 slope).
    const double top = *map.cellHeightAt(p.head<2>());
    ASSERT_LE(p.z(), top) << "point " << i;
    ASSERT_GE(p.z(), top - 0.005 - 1e-5) << "point " << i;
    on_tops += p.z() > top - 1e-4;  // hits are placed a thousandth of a cell inside
    const double range = (p - cloud.origin).norm();
    EXPECT_GE(range, 0.3 - 1e-6);
    EXPECT_LE(range, 4.0 + 1e-6);
    EXPECT_GT(p.x(), 2.0);  // in front of the camera
  }
  EXPECT_GT(on_tops, cloud.size() / 2);
}

TEST(DepthCamera, SeesNothingAboveTheHorizonOrOffTheMap) {
  const ElevationMap map = tiltedPlane(0.0);
  const DepthCamera camera(exactCamera());
  RandomEngine rng(1);
  // Looking up: every ray rises.
  EXPECT_EQ(camera.capture(map, cameraAt(5.0, 5.0, 0.5, -0.6), rng).size(), 0);
  // At the edge looking outwards: the rays leave the map before they come down.
  Eigen::Isometry3d outwards = cameraAt(9.9, 5.0, 1.0, 0.05);
  EXPECT_EQ(camera.capture(map, outwards, rng).size(), 0);
}

TEST(DepthCamera, RangeNoiseIsSeededAndOfTheModelledSize) {
  const ElevationMap map = tiltedPlane(0.0);
  DepthCameraParams p;
  p.noise = {0.01, 0.0};
  const DepthCamera camera(p);
  RandomEngine a(7), b(7);
  const Eigen::Isometry3d pose = cameraAt(2.0, 5.0, 1.0, 0.7);
  const PointCloud first = camera.capture(map, pose, a), second = camera.capture(map, pose, b);
  ASSERT_EQ(first.size(), second.size());
  EXPECT_TRUE(first.points.isApprox(second.points, 0.0f));
  // Range noise of 1 cm along rays about 45 degrees down: height errors of about 7 mm RMS.
  double sum2 = 0.0;
  for (long i = 0; i < first.size(); ++i) sum2 += std::pow(first.points(2, i), 2);
  const double rms = std::sqrt(sum2 / static_cast<double>(first.size()));
  EXPECT_GT(rms, 0.004);
  EXPECT_LT(rms, 0.011);
}

TEST(DepthCamera, RejectsImpossibleParametersNamingTheKey) {
  DepthCameraParams p;
  p.horizontal_fov_rad = 4.0;
  try {
    DepthCamera camera(p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("horizontal_fov_rad"), std::string::npos) << e.what();
  }
  p = {};
  p.width_px = 0;
  EXPECT_THROW(DepthCamera camera(p), InputError);
}

}  // namespace
}  // namespace terranav
