// checkTrajectory, outcome based: an S-curve on flat ground is physically safe with a force
// angle near the flat-ground margin, and a path that drives down a ramp steeper than the
// robot's geometric limit (0.85 rad against atan(0.055 / 0.065) = 0.70 rad) reports tipping and
// a negative force angle. The speeds of timed poses and bad input.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/navigation/trajectory_check.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

RobotParams simRobot() {
  return loadRobotParams(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/robots/sim_robot.yaml");
}

// 4 m x 1.6 m at 2 cm from (-2, -0.8); height by x.
template <typename F>
ElevationMap profileMap(F height) {
  GridGeometry g;
  g.resolution = 0.02;
  g.size_x = 200;
  g.size_y = 80;
  g.origin = Eigen::Vector2d(-2.0, -0.8);
  ElevationMap map(g);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      map.at(ix, iy) = static_cast<float>(height(g.cellCenter({ix, iy}).x()));
  return map;
}

bool has(const TrajectoryCheck& c, SimEventKind kind) {
  for (const SimEvent& e : c.events)
    if (e.kind == kind) return true;
  return false;
}

TEST(CheckTrajectory, AnSCurveOnFlatGroundIsSafe) {
  const ElevationMap map = profileMap([](double) { return 0.1; });
  const RobotParams robot = simRobot();
  const Path path{{-1.5, 0.0, 0}, {-0.8, 0.0, 0}, {-0.2, 0.4, 0}, {0.5, 0.4, 0}, {1.2, 0.0, 0}};
  const TrajectoryCheck c = checkTrajectory({&map, nullptr, &robot}, constantSpeed(path, 0.3));
  EXPECT_TRUE(c.reached);
  EXPECT_TRUE(c.safe) << c.summary();
  EXPECT_TRUE(c.events.empty()) << c.summary();
  // Flat-ground margin atan(0.055 / 0.07) = 0.67 rad, less what accelerating and turning take.
  EXPECT_GT(c.min_stability_rad, 0.5) << c.summary();
  EXPECT_NEAR(c.min_static_margin_rad, std::atan(0.055 / robot.com_height_m), 0.03);
  EXPECT_EQ(c.stability.size(), c.executed.size());
  EXPECT_NEAR(c.executed.back().x, 1.2, 0.15);
}

TEST(CheckTrajectory, DrivingDownATooSteepRampTipsTheRobot) {
  const double slope = 0.85, top = 0.3, length = top / std::tan(slope);
  const ElevationMap map = profileMap([&](double x) {
    return x < 0.0 ? top : x < length ? top - std::tan(slope) * x : 0.0;
  });
  const RobotParams robot = simRobot();
  const Path path{{-1.0, 0.0, 0}, {1.5, 0.0, 0}};
  const TrajectoryCheck c = checkTrajectory({&map, nullptr, &robot}, constantSpeed(path, 0.3));
  EXPECT_TRUE(has(c, SimEventKind::kTipped)) << c.summary();
  EXPECT_FALSE(c.safe);
  EXPECT_LT(c.min_stability_rad, 0.0) << c.summary();
  ASSERT_TRUE(c.first_unstable_edge.has_value()) << c.summary();
  EXPECT_EQ(*c.first_unstable_edge, SupportEdge::kFront) << c.summary();  // it tips nose first
}

TEST(CheckTrajectory, TimedPosesGiveSpeedsAndBadInputIsRefused) {
  const Path poses{{0.0, 0.0, 0.2}, {0.03, 0.0, 0.2}, {0.07, 0.0, 0.2}, {0.1, 0.0, 0.2}};
  const SpeedPath t = timedPoses(poses, 0.1);
  ASSERT_EQ(t.speeds_mps.size(), 4u);
  EXPECT_NEAR(t.speeds_mps[0], 0.3, 1e-12);
  EXPECT_NEAR(t.speeds_mps[1], 0.35, 1e-12);
  EXPECT_NEAR(t.speeds_mps[3], 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(t.start.yaw, 0.2);
  const ElevationMap map = profileMap([](double) { return 0.0; });
  const RobotParams robot = simRobot();
  EXPECT_THROW(checkTrajectory({&map, nullptr, &robot}, constantSpeed({{0, 0, 0}}, 0.3)),
               InputError);
  SpeedPath bad = constantSpeed({{0, 0, 0}, {1, 0, 0}}, 0.3);
  bad.speeds_mps[1] = -1.0;
  EXPECT_THROW(checkTrajectory({&map, nullptr, &robot}, bad), InputError);
  EXPECT_THROW(checkTrajectory({&map, nullptr, &robot}, constantSpeed({{5, 0, 0}, {6, 0, 0}}, 0.3)),
               InputError);  // off the map
}

}  // namespace
}  // namespace terranav
