// The Bullet robot against the paper's obstacles, outcome based: the gentle ramp is climbed, an
// 8 cm brick (a static box) stops it, the 1.5 cm ledge and the 2.5 cm pit are passed, it rests
// on a box where the box's top is, and two fresh worlds give the same trajectory.

#include <cmath>

#include <gtest/gtest.h>

#include "sim_test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/sim/bullet_world.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

using test::simRobot;

// 3 m x 1.2 m at 2 cm, ground at 0, x in [-0.5, 2.5].
struct Track {
  ElevationMap map;
  std::vector<SolidBox> solids;
  Track() {
    GridGeometry g;
    g.resolution = 0.02;
    g.size_x = 150;
    g.size_y = 60;
    g.origin = Eigen::Vector2d(-0.5, -0.6);
    map = makeFlatMap(g, 0.0);
  }
  // A box primitive (top absolute, or raised by `plateau` over the ground) with its solid.
  void box(const Box2& b, double value, HeightCombine combine) {
    const auto ground = heightRangeIn(map, b);
    drawBox(map, b, value, combine);
    if (auto solid = solidOfBox(map, b, *ground, 0.005)) solids.push_back(*solid);
  }
  // Drives at v for duration_s from x = 0 facing +x.
  std::unique_ptr<BulletWorld> drive(double v, double duration_s,
                                     const BulletRobotParams& params = {}) const {
    auto world =
        std::make_unique<BulletWorld>(map, solids, simRobot(), Pose2{0.0, 0.0, 0.0}, params);
    world->drive({v, 0.0}, duration_s);
    return world;
  }
};

bool has(const BulletWorld& w, SimEventKind kind) {
  for (const SimEvent& e : w.events())
    if (e.kind == kind) return true;
  return false;
}

TEST(BulletObstacles, AnEightCentimetreBrickIsAWall) {
  Track t;
  t.box({{0.5, -0.2}, {0.7, 0.2}}, 0.08, HeightCombine::kMax);
  ASSERT_EQ(t.solids.size(), 1u);
  const auto w = t.drive(0.3, 4.0);
  EXPECT_LT(w->planarPose().x + 0.1, 0.52);  // the nose is still in front of the brick
  EXPECT_TRUE(has(*w, SimEventKind::kStuck));
  EXPECT_FALSE(w->tippedOver());
}

TEST(BulletObstacles, TheLedgeAndThePitArePassed) {
  Track ledge;
  ledge.box({{0.5, -0.1}, {0.54, 0.1}}, 0.015, HeightCombine::kAdd);
  ASSERT_EQ(ledge.solids.size(), 1u);
  const auto over = ledge.drive(0.3, 3.5);
  EXPECT_GT(over->planarPose().x, 0.8);
  EXPECT_FALSE(over->tippedOver());
  EXPECT_FALSE(has(*over, SimEventKind::kStuck));

  Track pit;
  pit.box({{0.5, -0.15}, {0.8, 0.15}}, -0.025, HeightCombine::kAdd);
  EXPECT_TRUE(pit.solids.empty());  // a pit's walls stay in the heightfield
  const auto through = pit.drive(0.3, 4.0);
  EXPECT_GT(through->planarPose().x, 1.0);
  EXPECT_FALSE(through->tippedOver());
}

TEST(BulletObstacles, TheChassisOwnFrictionDecidesWhetherItsNoseRidesUpAStep) {
  // A 3.7 cm step, above the 2 cm clearance: the chassis nose meets the wall first. With the
  // wheels' grip (mu 4) the nose jams against the wall; a slippery chassis (mu 0.1) slides up
  // and the robot drives onto the step.
  Track t;
  t.box({{0.5, -0.3}, {1.5, 0.3}}, 0.037, HeightCombine::kMax);
  ASSERT_EQ(t.solids.size(), 1u);
  const auto grippy = t.drive(0.3, 4.0);
  EXPECT_LT(grippy->planarPose().x, 0.5);  // its wheels still in front of the wall
  BulletRobotParams slippery;
  slippery.chassis_friction = 0.05;
  const auto up = t.drive(0.3, 4.0, slippery);
  EXPECT_GT(up->planarPose().x, 0.7);
  EXPECT_NEAR(up->chassisPose().translation().z(), 0.037 + chassisCentreHeight(simRobot()), 0.02);
}

TEST(BulletObstacles, TheGentleRampIsClimbed) {
  Track t;
  const double rise = 0.1, length = rise / std::tan(0.12);
  drawRamp(t.map, {0.2, 0.0}, {0.2 + length, 0.0}, 1.0, 0.0, rise, HeightCombine::kMax);
  t.box({{0.2 + length, -0.5}, {2.4, 0.5}}, rise, HeightCombine::kMax);
  const auto w = t.drive(0.3, 5.0);
  EXPECT_GT(w->planarPose().x, 0.2 + length + 0.2);  // on the platform
  EXPECT_GT(w->chassisPose().translation().z(), rise + 0.05);
  EXPECT_FALSE(w->tippedOver());
  EXPECT_FALSE(has(*w, SimEventKind::kStuck));
  EXPECT_FALSE(has(*w, SimEventKind::kSlid));
}

TEST(BulletObstacles, RestsOnABoxAtItsTop) {
  Track t;
  t.box({{-0.3, -0.3}, {0.3, 0.3}}, 0.2, HeightCombine::kMax);
  BulletWorld w(t.map, t.solids, simRobot(), {0.0, 0.0, 0.0});
  w.drive({0.0, 0.0}, 1.0);
  const RobotParams r = simRobot();
  EXPECT_NEAR(w.chassisPose().translation().z(), 0.2 + r.clearance_m + 0.5 * r.height_m, 0.01);
}

TEST(BulletObstacles, TwoFreshWorldsGiveTheSameTrajectory) {
  Track t;
  t.box({{0.5, -0.1}, {0.54, 0.1}}, 0.015, HeightCombine::kAdd);
  const auto a = t.drive(0.3, 2.0), b = t.drive(0.3, 2.0);
  EXPECT_EQ(a->chassisPose().translation(), b->chassisPose().translation());
  EXPECT_EQ(a->events().size(), b->events().size());
}

TEST(BulletObstacles, BadSolidsAndUnknownStartCellsAreInputErrors) {
  Track t;
  std::vector<SolidBox> bad{{{{0.5, 0.0}, {0.4, 0.2}}, 0.0, 0.1}};
  EXPECT_THROW(BulletWorld(t.map, bad, simRobot(), {0.0, 0.0, 0.0}), InputError);
  bad[0] = {{{0.4, 0.0}, {0.5, 0.2}}, 0.0, std::nan("")};
  EXPECT_THROW(BulletWorld(t.map, bad, simRobot(), {0.0, 0.0, 0.0}), InputError);
  ElevationMap holey = t.map;
  holey.at(25, 30) = std::nanf("");  // the cell under (0.01, 0.01)
  EXPECT_THROW(BulletWorld(holey, {}, simRobot(), {0.01, 0.01, 0.0}), InputError);
  EXPECT_NO_THROW(BulletWorld(holey, {}, simRobot(), {1.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace terranav
