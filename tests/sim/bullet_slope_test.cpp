// Tipping and sliding on the paper's steep ramp (0.59 rad) are told apart by the events: with
// the wheels' friction (2 on 2, Bullet multiplies: mu = 4, friction limit atan(4) = 76 deg) the
// robot driven up at 0.5 m/s tips over backwards without sliding first, and it stands on the
// ramp nose downhill with its brakes on; on a slippery ramp (mu = 0.25, limit 14 deg) the same
// braked robot slides instead.

#include <cmath>

#include <gtest/gtest.h>

#include "sim_test_support.hpp"
#include "terranav/sim/bullet_world.hpp"

namespace terranav {
namespace {

using test::simRobot;

// 4 m x 4 m at 5 cm, falling towards +x at slope_rad.
ElevationMap downhillPlusX(double slope_rad) {
  return test::planeMap(-std::tan(slope_rad), 0.0, 0.0, 80);
}

double timeOf(const BulletWorld& w, SimEventKind kind) {
  for (const SimEvent& e : w.events())
    if (e.kind == kind) return e.time_s;
  return INFINITY;
}

constexpr double kSteepRad = 0.59;

TEST(BulletSlope, TheSteepRampTipsTheRobotDrivenUpWithoutASlide) {
  BulletWorld w(downhillPlusX(kSteepRad), simRobot(), {0.8, 0.0, M_PI});  // facing uphill
  w.drive({0.5, 0.0}, 1.5);
  ASSERT_TRUE(w.tippedOver());
  EXPECT_LT(timeOf(w, SimEventKind::kTipped), timeOf(w, SimEventKind::kSlid));
}

TEST(BulletSlope, BrakedNoseDownhillItStandsOnTheSteepRampAndSlidesOnlyWhenSlippery) {
  BulletWorld grippy(downhillPlusX(kSteepRad), simRobot(), {-0.8, 0.0, 0.0});
  grippy.drive({0.0, 0.0}, 2.0);
  EXPECT_FALSE(grippy.tippedOver());
  EXPECT_EQ(timeOf(grippy, SimEventKind::kSlid), INFINITY);
  EXPECT_NEAR(grippy.planarPose().x, -0.8 + 0.07 * std::sin(kSteepRad), 0.03);

  BulletRobotParams slippery;
  slippery.friction = 0.5;  // 0.25 combined
  BulletWorld sliding(downhillPlusX(kSteepRad), simRobot(), {-0.8, 0.0, 0.0}, slippery);
  sliding.drive({0.0, 0.0}, 1.0);
  EXPECT_LT(timeOf(sliding, SimEventKind::kSlid), timeOf(sliding, SimEventKind::kTipped));
  EXPECT_GT(sliding.planarPose().x, 0.0);
}

TEST(BulletSlope, BrakedWheelsHoldUpToTheFrictionConeInEveryDirection) {
  // A slippery robot (mu 0.25: it slides at atan(0.25) = 0.245 rad) on a tilt table whose
  // downhill lies ahead, diagonal or to the side. Coulomb's friction is a cone: the same limit in
  // every direction. (Friction clamped per row would hold the diagonal up to atan(0.25 sqrt 2)
  // = 0.34 rad.)
  BulletRobotParams slippery;
  slippery.friction = 0.5;  // 0.25 combined
  for (const double direction : {0.0, M_PI / 4, M_PI / 2})
    for (const double slope : {0.2, 0.3}) {
      BulletWorld w(test::planeMap(0.0, 0.0), simRobot(), {0.0, 0.0, 0.0}, slippery);
      w.setGravity(9.81 * Eigen::Vector3d(std::sin(slope) * std::cos(direction),
                                          std::sin(slope) * std::sin(direction), -std::cos(slope)));
      w.drive({0.0, 0.0}, 2.0);
      const double moved = w.planarPose().position().norm();
      if (slope < std::atan(0.25))
        EXPECT_LT(moved, 0.01) << "direction " << direction << ", slope " << slope;
      else
        EXPECT_GT(moved, 0.1) << "direction " << direction << ", slope " << slope;
      EXPECT_FALSE(w.tippedOver());
    }
}

}  // namespace
}  // namespace terranav
