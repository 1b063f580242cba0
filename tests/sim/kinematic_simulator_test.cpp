// Kinematic simulator: the authors' integration order, limits, trajectory record, stuck flag.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/sim/kinematic_simulator.hpp"

namespace terranav {
namespace {

TEST(KinematicSimulator, YawIsIntegratedBeforePosition) {
  const Pose2 p = DiffDriveModel::step({1.0, 2.0, 0.0}, {0.5, 1.0}, 0.1);
  EXPECT_DOUBLE_EQ(p.yaw, 0.1);
  EXPECT_DOUBLE_EQ(p.x, 1.0 + 0.5 * std::cos(0.1) * 0.1);  // cos of the *new* yaw
  EXPECT_DOUBLE_EQ(p.y, 2.0 + 0.5 * std::sin(0.1) * 0.1);
}

TEST(KinematicSimulator, CommandsAreLimitedAndRecorded) {
  const DiffDriveModel model;  // |v| <= 0.5, |w| <= 1.3, 1 m/s^2, 2 rad/s^2
  KinematicSimulator sim(model, {0.0, 0.0, 0.0});
  sim.step({2.0, 5.0});
  EXPECT_NEAR(sim.velocity().v, 0.1, 1e-12);  // acceleration limit from rest
  EXPECT_NEAR(sim.velocity().w, 0.2, 1e-12);
  for (int i = 0; i < 20; ++i) sim.step({2.0, 5.0});
  EXPECT_NEAR(sim.velocity().v, 0.5, 1e-12);  // velocity limits
  EXPECT_NEAR(sim.velocity().w, 1.3, 1e-12);
  EXPECT_EQ(sim.steps(), 21);
  EXPECT_EQ(sim.trajectory().size(), 22u);
  EXPECT_NEAR(sim.time(), 2.1, 1e-12);
  EXPECT_THROW(KinematicSimulator(model, {}, 0.0), InputError);
}

TEST(KinematicSimulator, ACommandDelayKeepsThePreviousCommandInForce) {
  const DiffDriveModel model;
  KinematicSimulator now(model, {0.0, 0.0, 0.0});
  KinematicSimulator late(model, {0.0, 0.0, 0.0}, 0.1, 0.04);
  const double expected_now[] = {0.01, 0.02, 0.02};
  // From rest the first 0.04 s stand still; the stop acts 0.04 s late: the same distance, later.
  const double expected_late[] = {0.1 * 0.06, 0.1 * 0.06 + 0.1 * 0.1, 0.02};
  const Twist commands[] = {{0.1, 0.0}, {0.1, 0.0}, {0.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    now.step(commands[i]);
    late.step(commands[i]);
    EXPECT_NEAR(now.pose().x, expected_now[i], 1e-12) << "step " << i;
    EXPECT_NEAR(late.pose().x, expected_late[i], 1e-12) << "step " << i;
    EXPECT_EQ(late.velocity().v, now.velocity().v);  // the command the period ends with
  }
  EXPECT_EQ(late.steps(), 3);
  for (const double bad : {-0.01, 0.1, std::nan("")})
    EXPECT_THROW(KinematicSimulator(model, {}, 0.1, bad), InputError) << bad;
}

TEST(KinematicSimulator, BatchRolloutMatchesTheSingleStep) {
  const DiffDriveModel model;
  RolloutBatch b;
  b.resize(3, 4);
  b.v.setConstant(0.4f);
  b.w.setConstant(0.3f);
  b.v(1, 0) = 3.0f;  // clamped to the acceleration limit from 0.2 m/s
  const Pose2 start{1.0, -1.0, 0.5};
  model.rollout(start, {0.2, 0.0}, 0.1, b);
  EXPECT_NEAR(b.v(1, 0), 0.3f, 1e-6);
  Pose2 p = start;
  Twist previous{0.2, 0.0};
  for (int t = 0; t < 4; ++t) {
    const Twist u = model.limit({0.4, 0.3}, previous, 0.1);
    p = DiffDriveModel::step(p, u, 0.1);
    previous = u;
    EXPECT_NEAR(b.x(0, t), p.x, 1e-5);
    EXPECT_NEAR(b.y(0, t), p.y, 1e-5);
  }
}

TEST(StuckDetector, FlagsNoProgressOverTheWindow) {
  StuckDetector moving(10, 0.1);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(moving.update(5.0 - 0.05 * i));  // steady progress
  StuckDetector d(10, 0.1);
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(d.update(5.0 - 0.001 * i));  // first + 9 steps
  EXPECT_TRUE(d.update(4.99));
  EXPECT_FALSE(d.update(4.8));  // progress clears it
}

}  // namespace
}  // namespace terranav
