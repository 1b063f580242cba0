// The pieces of `bench physics` that need no long Bullet runs: the critical-angle search on a
// known step function, and the analytic limits beside Bullet's (hand-computed: atan(d / h) at
// the robot's centre of mass, which the Bullet model keeps, and its outer wheel rims, atan(mu), and
// the force angle with 1 m/s^2).

#include <cmath>

#include <gtest/gtest.h>

#include "../../src/experiments/physics_runs.hpp"

namespace terranav::physics {
namespace {

RobotParams simRobot() {
  return loadRobotParams(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/robots/sim_robot.yaml");
}

TEST(PhysicsBench, TheSearchBisectsToTheStepOfAMonotoneOutcome) {
  int calls = 0;
  const auto run = [&](double s) {
    ++calls;
    RampRun r;
    r.slope_rad = s;
    r.failed = s >= 0.6789;
    r.failure = r.failed ? "tipped" : "";
    return r;
  };
  const CriticalAngle c = findCriticalAngle(run, 0.1, 1.4, 0.1, 0.002);
  EXPECT_LT(c.pass_rad, 0.6789);
  EXPECT_GE(c.fail_rad, 0.6789);
  EXPECT_LE(c.fail_rad - c.pass_rad, 0.002);
  EXPECT_EQ(c.failure, "tipped");
  EXPECT_EQ(static_cast<int>(c.runs.size()), calls);
  EXPECT_LE(calls, 7 + 6);  // coarse steps to 0.7, then six halvings of 0.1
  // No failure up to the end of the scan: no failure angle.
  const CriticalAngle none = findCriticalAngle(
      [](double s) {
        RampRun r;
        r.slope_rad = s;
        return r;
      },
      0.1, 0.5, 0.1, 0.002);
  EXPECT_TRUE(std::isnan(none.fail_rad));
  EXPECT_NEAR(none.pass_rad, 0.5, 1e-9);
}

TEST(PhysicsBench, AnalyticLimitsAtTheModelsCentreOfMass) {
  const RobotParams robot = simRobot();
  SweepSpec down;
  down.facing = Facing::kDownhill;
  const double h = robot.com_height_m;  // the Bullet model honours the file's
  EXPECT_NEAR(h, 0.07, 1e-12);
  // Its chassis' own centre of mass sits higher, to make up for the wheels' 0.4 kg at 0.04 m.
  EXPECT_NEAR(chassisComHeight(robot, down.bullet), (0.07 * 2.4 - 0.4 * 0.04) / 2.0, 1e-12);
  const AnalyticLimits standing = analyticLimits(robot, down, 0.0);
  EXPECT_NEAR(standing.geometric_rad, std::atan(0.055 / h), 1e-9);
  EXPECT_NEAR(standing.with_acceleration_rad, standing.geometric_rad, 1e-6);  // acos near 0
  EXPECT_NEAR(standing.friction_rad, std::atan(4.0), 1e-12);
  EXPECT_NEAR(standing.friction_with_acceleration_rad, std::atan(4.0), 1e-9);
  // Driving down and braking at 1 m/s^2: the net force per unit mass has g sin(s) + 1 along the
  // slope, so the front edge reaches 0 where atan((g sin s + 1) / (g cos s)) = atan(a / h).
  down.speed_mps = 0.25;
  const AnalyticLimits braking = analyticLimits(robot, down, 1.0);
  const double s = braking.with_acceleration_rad;
  EXPECT_NEAR(std::atan((9.81 * std::sin(s) + 1.0) / (9.81 * std::cos(s))), std::atan(0.055 / h),
              1e-6);
  EXPECT_LT(s, standing.geometric_rad - 0.05);
  // Sideways: atan(half the outer-rim track / h) (wheel centres 0.18 m apart, wheels 0.03 m
  // wide); a forward acceleration does not move the lateral limit.
  SweepSpec across;
  across.facing = Facing::kAcross;
  across.speed_mps = 0.25;
  EXPECT_NEAR(analyticLimits(robot, across, 1.0).with_acceleration_rad, std::atan(0.105 / h), 1e-6);
  // The slippery robot: friction 0.5 on 0.5.
  across.bullet.friction = 0.5;
  EXPECT_NEAR(analyticLimits(robot, across, 0.0).friction_rad, std::atan(0.25), 1e-12);
  EXPECT_TRUE(std::isnan(analyticLimits(robot, across, 1.0).braking_slide_rad));
  // Braking downhill from 0.25 m/s at 1 m/s^2 on it: past the traction limit the braking
  // overruns the stop; the slid rule (3 cm) sees it where 0.25^2 / 2 (1 / a_f - 1) = 0.03,
  // a_f = g (0.25 cos s - sin s).
  down.bullet.friction = 0.5;
  const AnalyticLimits slippery = analyticLimits(robot, down, 1.0);
  const double b = slippery.braking_slide_rad;
  const double a_f = 9.81 * (0.25 * std::cos(b) - std::sin(b));
  EXPECT_NEAR(0.5 * 0.25 * 0.25 * (1.0 / a_f - 1.0), 0.03, 1e-6);
  EXPECT_GT(b, slippery.friction_with_acceleration_rad);
  EXPECT_LT(b, slippery.friction_rad);
}

// Bullet against the analytic static limit on a heightfield plane: the braked robot stands
// 0.03 rad below it and tips 0.03 rad above it, nose downhill and sideways.
TEST(PhysicsBench, OnAHeightfieldTheBrakedRobotTipsWithin3CentiradiansOfItsStaticLimit) {
  const RobotParams robot = simRobot();
  for (const Facing facing : {Facing::kDownhill, Facing::kAcross}) {
    SweepSpec spec;
    spec.facing = facing;
    const double limit = analyticLimits(robot, spec, 0.0).geometric_rad;
    const RampRun below = runRamp(robot, spec, limit - 0.03);
    EXPECT_FALSE(below.failed) << toString(facing) << ": " << below.failure;
    const RampRun above = runRamp(robot, spec, limit + 0.03);
    EXPECT_TRUE(above.failed) << toString(facing);
    EXPECT_EQ(above.failure, "tipped") << toString(facing);
  }
}

}  // namespace
}  // namespace terranav::physics
