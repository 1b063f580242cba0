// Path following under the authors' protocol on analytic maps: a cone is driven around, pits
// are avoided under Slope-Roughness, runs are reproducible, bad tasks are rejected.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/navigation/path_follower.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

ControllerPreset preset(const std::string& name) {
  return loadControllerPreset(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/controllers/" + name +
                              ".yaml");
}

/// The paper's map 1 in closed form: 10 x 10 m centred on 0, truncated cone of base radius
/// 3.5 m, top radius 1.5 m, height 2.5 m.
ElevationMap coneMap() {
  GridGeometry g;
  g.origin = {-5.0, -5.0};
  g.resolution = 0.05;
  g.size_x = g.size_y = 200;
  ElevationMap map = makeFlatMap(g, 0.0);
  drawCone(map, Eigen::Vector2d::Zero(), 7.0, 3.0, 2.5, HeightCombine::kMax);
  return map;
}

/// 12 x 5 m flat map centred on 0 with a 0.5 x 2.5 m pit, 0.05 m deep, across the x axis.
ElevationMap pitMap() {
  GridGeometry g;
  g.origin = {-6.0, -2.5};
  g.resolution = 0.05;
  g.size_x = 240;
  g.size_y = 100;
  ElevationMap map(g, Eigen::MatrixXf::Zero(240, 100));
  for (int ix = 0; ix < 240; ++ix) {
    for (int iy = 0; iy < 100; ++iy) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (std::abs(c.x()) < 0.25 && std::abs(c.y()) < 1.25) map.at(ix, iy) = -0.05f;
    }
  }
  return map;
}

/// A map with a preset applied to the default robot (the paper's 0.3 m disk).
struct World {
  ControllerSetup setup;
  std::unique_ptr<TerrainModel> model;
  std::unique_ptr<TrajectoryCost> cost;
  World(ElevationMap m, const std::string& preset_name)
      : setup(resolveController(preset(preset_name), RobotParams{})) {
    model = std::make_unique<TerrainModel>(std::move(m), setup.terrain);
    cost = std::make_unique<TrajectoryCost>(model->costModel());
  }
  FollowResult run(const NavTask& task, std::uint64_t seed = 3,
                   const Path* global_path = nullptr) const {
    MppiParams params = setup.mppi;
    params.seed = seed;
    MppiController c(*cost, params);
    if (global_path == nullptr) return followTask(c, model->validity(), task);
    const auto plant =
        makePlant(PlantKind::kKinematic, {}, params.limits, task.start, FollowOptions{}.dt);
    return followTask(c, model->validity(), task, *plant, FollowOptions{}, global_path);
  }
};

TEST(PathFollower, StraightPathOnFlatMapReachesTheGoal) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 160;
  g.size_y = 60;
  const World w(ElevationMap(g, Eigen::MatrixXf::Zero(160, 60)), "authors_sr");
  const FollowResult r = w.run({0, {0.5, 1.5, 0.0}, {7.5, 1.5, 0.0}});
  EXPECT_EQ(r.status, FollowStatus::kReached);
  EXPECT_TRUE(r.safe);
  EXPECT_LE(r.final_distance_m, 0.3);
  // 6.7 m to the tolerance circle at <= 0.5 m/s: at least 134 steps, and not much longer.
  EXPECT_GE(r.steps, 134);
  EXPECT_LT(r.path_length_m, 7.0 * 1.05);
  EXPECT_EQ(r.control_time_s.size(), static_cast<std::size_t>(r.steps));
}

TEST(PathFollower, AGlobalPathLeadsRoundAWallTheStraightLineRunsInto) {
  // A wall 0.4 m high across the line from y = 0 to 2.2 of a 8 x 3 m map; the way round is
  // at y > 2.2. Straight to the goal the robot stalls at the wall; along the path it gets there.
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 160;
  g.size_y = 60;
  ElevationMap map(g, Eigen::MatrixXf::Zero(160, 60));
  for (int ix = 78; ix < 82; ++ix)
    for (int iy = 0; iy < 44; ++iy) map.at(ix, iy) = 0.4f;
  const World w(std::move(map), "authors_sr");
  const NavTask task{0, {1.0, 1.0, 0.0}, {7.0, 1.0, 0.0}};
  EXPECT_NE(w.run(task).status, FollowStatus::kReached);
  const Path round{{1.0, 1.0, 0.0}, {3.0, 2.6, 0.0}, {5.0, 2.6, 0.0}, {7.0, 1.0, 0.0}};
  const FollowResult r = w.run(task, 3, &round);
  EXPECT_EQ(r.status, FollowStatus::kReached) << toString(r.status);
  for (const Pose2& p : r.trajectory) EXPECT_FALSE(p.x > 3.8 && p.x < 4.2 && p.y < 2.3);
}

TEST(PathFollower, ConeIsDrivenAroundNeverOver) {
  for (const char* name : {"authors_st", "authors_sr"}) {
    const World w(coneMap(), name);
    const FollowResult r = w.run({1, {4.5, 0.0, M_PI}, {-4.5, -0.5, M_PI}});
    EXPECT_EQ(r.status, FollowStatus::kReached) << name;
    double highest = 0.0;
    for (const Pose2& p : r.trajectory)
      highest = std::max(highest, *w.model->map().heightAt(p.position()));
    EXPECT_LT(highest, 0.05) << name;  // the flank starts at r = 3.5 m
    // Around, not through: the detour is longer than the 9 m straight line.
    EXPECT_GT(r.path_length_m, 10.0) << name;
  }
}

TEST(PathFollower, PitsAreAvoidedUnderSlopeRoughness) {
  // A pit square across the line is a local minimum for the authors' preset (it stops in
  // front of it, as in their two failures); the tuned preset's arc sequences find the detour.
  const World w(pitMap(), "terranav_sr");
  const FollowResult r = w.run({2, {-4.0, 0.1, 0.0}, {4.0, 0.1, 0.0}});
  EXPECT_EQ(r.status, FollowStatus::kReached);
  EXPECT_TRUE(r.safe) << r.first_fault;
  for (const Pose2& p : r.trajectory) {
    const bool over_pit = std::abs(p.x) < 0.25 && std::abs(p.y) < 1.25;
    EXPECT_FALSE(over_pit) << p.x << " " << p.y;
  }
}

TEST(PathFollower, SameSeedGivesTheIdenticalTrajectory) {
  const World w(pitMap(), "authors_st");
  const NavTask task{3, {-4.0, -1.0, 0.3}, {3.0, 1.0, 0.0}};
  const FollowResult a = w.run(task, 11), b = w.run(task, 11);
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
    EXPECT_EQ(a.trajectory[i].y, b.trajectory[i].y);
    EXPECT_EQ(a.trajectory[i].yaw, b.trajectory[i].yaw);
  }
  const FollowResult c = w.run(task, 12);
  EXPECT_NE(c.trajectory[20].x, a.trajectory[20].x);
}

TEST(PathFollower, GoalOffTheMapIsAnInputError) {
  const World w(pitMap(), "authors_sr");
  try {
    w.run({7, {-4.0, 0.0, 0.0}, {9.0, 0.0, 0.0}});
    FAIL() << "goal off the map accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("task 7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
  }
  FollowOptions bad;
  bad.max_steps = 0;
  EXPECT_THROW(bad.validate(), InputError);
}

}  // namespace
}  // namespace terranav
