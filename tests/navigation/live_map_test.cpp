// The closed loop's mapping half with the robot tipping over: a base on its side stands on no
// footprint, so the update skips the footprint fill (the mapper refuses a support plane that
// steep) and still integrates the scan, instead of ending the run with an input error.

#include <cmath>

#include <gtest/gtest.h>

#include "../../src/navigation/live_map.hpp"
#include "terranav/core/error.hpp"

namespace terranav {
namespace {

TEST(LiveMap, AnUpdateWithTheRobotOnItsSideSkipsTheFootprintFill) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 80;
  g.size_y = 80;
  const ElevationMap truth(g, Eigen::MatrixXf::Zero(g.size_x, g.size_y));
  Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
  upright.translation() = Eigen::Vector3d(1.0, 2.0, 0.0);
  LiveMap live(truth, LiveMappingOptions{}, upright, 3);
  const long known_upright = live.update(upright).knownCount();
  EXPECT_GT(known_upright, 0);
  // Rolled 90 degrees onto its side (as in Bullet a moment before the tip event holds).
  Eigen::Isometry3d on_side = upright;
  on_side.linear() = Eigen::AngleAxisd(0.5 * M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  live.move(on_side);
  EXPECT_NO_THROW(live.update(on_side));
  EXPECT_GE(live.current().knownCount(), known_upright);
  // The mapper itself still refuses such a support plane by name.
  ElevationMapper mapper(g, ElevationMapperParams{});
  EXPECT_THROW(mapper.fillFootprint(on_side), InputError);
}

}  // namespace
}  // namespace terranav
