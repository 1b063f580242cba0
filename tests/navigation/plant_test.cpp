// The two plants behind followTask: on flat ground the Bullet robot ends within 5 cm of the
// kinematic unicycle after 3 s of the same commands, straight and on a gentle curve (at
// 0.2 rad/s its four skidding wheels turn it less and it ends 5.7 cm away); the Bullet plant
// records a 3D pose per step and reports no event there, and keeps the previous command in
// force for a command delay; bad plant names and delays are InputErrors.

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/navigation/plant.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

RobotParams simRobot() {
  return loadRobotParams(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/robots/sim_robot.yaml");
}

// 4 x 4 m of flat ground round the origin.
ElevationMap flatGround() {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 80;
  g.origin = Eigen::Vector2d(-2.0, -2.0);
  return makeFlatMap(g, 0.1);
}

TEST(Plant, KinematicAndBulletAgreeOnFlatGround) {
  const ElevationMap map = flatGround();
  const RobotParams robot = simRobot();
  const DiffDriveLimits limits = robot.driveLimits();
  for (const Twist command : {Twist{0.3, 0.0}, Twist{0.25, 0.1}}) {
    const Pose2 start{-1.0, -0.5, 0.3};
    auto kinematic = makePlant(PlantKind::kKinematic, {}, limits, start, 0.1);
    auto bullet = makePlant(PlantKind::kBullet, {&map, nullptr, &robot}, limits, start, 0.1);
    for (int i = 0; i < 30; ++i) {
      kinematic->step(command);
      bullet->step(command);
    }
    EXPECT_LT((kinematic->pose().position() - bullet->pose().position()).norm(), 0.05)
        << "command " << command.v << ", " << command.w;
    EXPECT_EQ(bullet->trajectory3d().size(), 31u);
    EXPECT_TRUE(bullet->events().empty());
    EXPECT_FALSE(bullet->failed());
    EXPECT_EQ(bullet->kind(), PlantKind::kBullet);
  }
}

TEST(Plant, TheBulletPlantHonoursTheCommandDelay) {
  const ElevationMap map = flatGround();
  const RobotParams robot = simRobot();
  const DiffDriveLimits limits = robot.driveLimits();
  const Pose2 start{-1.0, 0.0, 0.0};
  auto now = makePlant(PlantKind::kBullet, {&map, nullptr, &robot}, limits, start, 0.1);
  auto late = makePlant(PlantKind::kBullet, {&map, nullptr, &robot}, limits, start, 0.1, 0.05);
  for (int i = 0; i < 20; ++i) {
    now->step({0.3, 0.0});
    late->step({0.3, 0.0});
  }
  // At 0.3 m/s, 0.05 s behind is 1.5 cm.
  const double lag = now->pose().x - late->pose().x;
  EXPECT_GT(lag, 0.01);
  EXPECT_LT(lag, 0.02);
  EXPECT_EQ(late->trajectory3d().size(), 21u);  // one sample per control period
  EXPECT_NEAR(late->trajectory3d().back().time_s, 2.0, 1e-9);
  for (const double bad : {-0.01, 0.1})
    for (const PlantKind kind : {PlantKind::kKinematic, PlantKind::kBullet})
      EXPECT_THROW(makePlant(kind, {&map, nullptr, &robot}, limits, start, 0.1, bad), InputError)
          << toString(kind) << " " << bad;
}

TEST(Plant, NamesAreParsedStrictly) {
  EXPECT_EQ(parsePlantKind("bullet", "test", "--plant"), PlantKind::kBullet);
  EXPECT_EQ(parsePlantKind("kinematic", "test", "--plant"), PlantKind::kKinematic);
  EXPECT_THROW(parsePlantKind("gazebo", "test", "--plant"), InputError);
}

}  // namespace
}  // namespace terranav
