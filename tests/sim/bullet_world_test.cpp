// Bullet world: outcomes, not exact poses. The robot rests on the heightfield where the map says
// the ground is (Bullet centres a heightfield on its bounding box), drives forward and turns with
// the kinematic commands, and tips over on a side slope beyond the analytic static margin but
// not below it.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sim_test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/robot/tip_over.hpp"
#include "terranav/sim/bullet_world.hpp"

namespace terranav {
namespace {

// 3 m x 3 m at 5 cm from (-1.5, -1.5); height = 0.2 + gx * x + gy * y.
ElevationMap plane(double gx, double gy) { return test::planeMap(gx, gy, 0.2); }

TEST(BulletWorld, RestsOnTheGroundTheMapDescribes) {
  const RobotParams robot;
  BulletWorld world(plane(0.1, 0.0), robot, {0.5, 0.3, 0.0});
  world.drive({0.0, 0.0}, 1.0);
  const Eigen::Vector3d c = world.chassisPose().translation();
  // Chassis centre: clearance plus half its height above the ground, along the normal.
  const double expected =
      0.2 + 0.1 * c.x() + (robot.clearance_m + 0.5 * robot.height_m) * std::cos(std::atan(0.1));
  EXPECT_NEAR(c.z(), expected, 0.01);
  EXPECT_NEAR(c.x(), 0.5, 0.02);  // the brakes hold it on the 6 degree slope
  EXPECT_LT(world.tiltFromTerrainRad(), 0.05);
  EXPECT_NEAR(world.time(), 1.0, 1e-9);
}

TEST(BulletWorld, DrivesForwardAndTurnsLikeTheCommands) {
  const RobotParams robot;
  BulletWorld straight(plane(0.0, 0.0), robot, {-1.0, 0.0, 0.0});
  straight.drive({0.2, 0.0}, 3.0);
  const Pose2 end = straight.planarPose();
  EXPECT_NEAR(end.x, -1.0 + 0.6, 0.15);  // 0.2 m/s for 3 s, less the spin-up
  EXPECT_NEAR(end.y, 0.0, 0.05);
  EXPECT_NEAR(end.yaw, 0.0, 0.1);
  EXPECT_FALSE(straight.tippedOver());

  BulletWorld turning(plane(0.0, 0.0), robot, {0.0, 0.0, 0.0});
  turning.drive({0.0, 1.0}, 1.0);
  const Pose2 turned = turning.planarPose();
  // Counter-clockwise at the commanded rate: the wheel speeds allow for the skidding wheels
  // (without that, four wheels sliding sideways turn at 1 / (1 + (b / t)^2) = 0.77 of it).
  EXPECT_NEAR(turned.yaw, 1.0, 0.1);
  EXPECT_NEAR(turned.x, 0.0, 0.05);
}

TEST(BulletWorld, ArcsFollowTheCommandedTurnRate) {
  // Skid steering at 0.25 m/s on three turn rates: after 3 s the robot is within 5 cm of the
  // exact arc and its heading within 10 % of the commanded turn. (With the wheel speeds of the
  // plain track, four sliding wheels turn at 1 / (1 + (b / t)^2) = 0.77 of it: 0.23 m off at
  // 1 rad/s.)
  const RobotParams robot;
  const double v = 0.25, duration = 3.0;
  for (const double w : {0.1, 0.3, 1.0}) {
    BulletWorld world(plane(0.0, 0.0), robot, {-1.0, 0.0, 0.0});
    world.drive({v, w}, duration);
    const double yaw = w * duration;
    const Eigen::Vector2d arc(-1.0 + v / w * std::sin(yaw), v / w * (1.0 - std::cos(yaw)));
    const Pose2 end = world.planarPose();
    EXPECT_LT((end.position() - arc).norm(), 0.05) << "turn rate " << w;
    EXPECT_NEAR(end.yaw, yaw, 0.1 * yaw) << "turn rate " << w;
    EXPECT_FALSE(world.tippedOver());
  }
}

TEST(BulletWorld, AtTheMapsEdgeTheRobotLeavesTheMapWithoutFallingOff) {
  // The ground runs on past the border, as the kinematic side reads the map: driven over the
  // edge, the robot stays level and reports leaving the map (with a cliff at the edge its front
  // wheels would drop and it would pitch nose down).
  const RobotParams robot;
  BulletWorld world(plane(0.0, 0.0), robot, {1.2, 0.0, 0.0});
  world.drive({0.3, 0.0}, 1.6);
  const Pose2 end = world.planarPose();
  EXPECT_GT(end.x, 1.55);  // the chassis' centre is past the map's edge at 1.5
  EXPECT_LT(world.tiltFromTerrainRad(), 0.05);
  EXPECT_FALSE(world.tippedOver());
  bool left = false;
  for (const SimEvent& e : world.events()) left = left || e.kind == SimEventKind::kLeftMap;
  EXPECT_TRUE(left);
}

TEST(BulletWorld, TipsOverOnASideSlopeBeyondTheStaticMarginOnly) {
  const RobotParams robot;
  // Side slope (the plane rises along y, the robot faces +x): 5 degrees either side of the
  // lateral edge's angle atan(track / 2h) = 59 degrees, where the analytic margin changes sign.
  // (benchmarks/sim_bench: the Bullet robot rests on its wheels' outer rims, so it stands to
  // 62 degrees, where that support's margin reaches 0 at 62.4.)
  const double lateral = std::atan(0.5 * robot.track_width_m / robot.com_height_m);
  for (const double offset_deg : {-5.0, 5.0}) {
    const double slope = lateral + offset_deg * M_PI / 180.0;
    const double margin =
        staticTipOver(robot, Eigen::Vector2d(0.0, std::tan(slope)), 0.0).margin_rad;
    ASSERT_EQ(margin<0, offset_deg> 0);
    BulletWorld world(plane(0.0, std::tan(slope)), robot, {0.0, 0.0, 0.0});
    world.drive({0.0, 0.0}, 2.0);
    EXPECT_EQ(world.tippedOver(), margin < 0)
        << "slope " << slope * 180.0 / M_PI << " deg, static margin " << margin * 180.0 / M_PI
        << " deg, tilt from the terrain " << world.tiltFromTerrainRad() * 180.0 / M_PI << " deg";
  }
}

TEST(BulletWorld, ATiltTableTurnsGravityInsteadOfTheGround) {
  // Flat ground, gravity turned about y so that the robot (facing +x) stands nose downhill:
  // 0.3 rad is well inside its margin, 1.0 rad beyond it.
  const RobotParams robot;
  for (const double angle : {0.3, 1.0}) {
    BulletWorld world(plane(0.0, 0.0), robot, {0.0, 0.0, 0.0});
    world.setGravity(9.81 * Eigen::Vector3d(std::sin(angle), 0.0, -std::cos(angle)));
    world.drive({0.0, 0.0}, 2.0);
    EXPECT_EQ(world.tippedOver(), angle > 0.5) << "gravity turned by " << angle << " rad";
  }
  BulletWorld world(plane(0.0, 0.0), robot, {0.0, 0.0, 0.0});
  EXPECT_THROW(world.setGravity(Eigen::Vector3d(0.0, std::nan(""), -9.81)), InputError);
}

TEST(BulletWorld, RejectsBadInput) {
  const RobotParams robot;
  EXPECT_THROW(BulletWorld(plane(0, 0), robot, {9.0, 0.0, 0.0}), InputError);
  BulletRobotParams p;
  p.wheel_radius_m = 0.0;
  EXPECT_THROW(BulletWorld(plane(0, 0), robot, {0.0, 0.0, 0.0}, p), InputError);
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 10;
  EXPECT_THROW(BulletWorld(ElevationMap(g), robot, {0.2, 0.2, 0.0}), InputError);  // all unknown
  // A centre of mass so low that the chassis' own would have to sit below its box.
  RobotParams low = robot;
  low.com_height_m = 0.02;
  try {
    BulletWorld(plane(0, 0), low, {0.0, 0.0, 0.0});
    ADD_FAILURE() << "no error for com_height_m 0.02";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("com_height_m"), std::string::npos) << e.what();
  }
  BulletWorld world(plane(0, 0), robot, {0.0, 0.0, 0.0});
  EXPECT_THROW(world.drive({std::nan(""), 0.0}, 1.0), InputError);
}

}  // namespace
}  // namespace terranav
