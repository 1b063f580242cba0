// MPPI controller: reaches a goal on flat ground, stops when every sample collides, is
// deterministic for a seed, and rejects invalid parameters.

#include <cmath>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/mppi.hpp"

namespace terranav {
namespace {

/// Flat 6 x 4 m map with zero slope/roughness layers and no untraversable cell.
struct FlatWorld {
  ElevationMap map;
  TerrainLayers layers;
  explicit FlatWorld(float slope = 0.0f) {
    GridGeometry g;
    g.resolution = 0.05;
    g.size_x = 120;
    g.size_y = 80;
    map = ElevationMap(g, Eigen::MatrixXf::Zero(120, 80));
    layers.geometry = g;
    layers.slope_rad = Eigen::MatrixXf::Constant(120, 80, slope);
    layers.roughness_m = Eigen::MatrixXf::Zero(120, 80);
    layers.traversable = MaskLayer::Ones(120, 80);
    layers.distance_to_untraversable_m =
        Eigen::MatrixXf::Constant(120, 80, std::numeric_limits<float>::infinity());
  }
};

/// Drives the controller in closed loop with the shared unicycle; returns the poses.
Path drive(MppiController& c, Pose2 pose, const Pose2& goal, int steps) {
  Path poses{pose};
  Twist velocity;
  for (int i = 0; i < steps && distance(pose, goal) > 0.3; ++i) {
    const Path reference{pose, goal};
    const MppiCommand cmd = c.computeCommand(pose, velocity, reference, goal);
    EXPECT_TRUE(std::isfinite(cmd.twist.v) && std::isfinite(cmd.twist.w));
    velocity = cmd.twist;
    pose = DiffDriveModel::step(pose, velocity, 0.1);
    poses.push_back(pose);
  }
  return poses;
}

TEST(MppiController, StraightPathOnFlatMapReachesTheGoal) {
  const FlatWorld w;
  const TerrainCostModel model(w.map, w.layers, CostParams{});
  const TrajectoryCost cost(model);
  MppiController c(cost, MppiParams{});
  const Pose2 start{0.5, 2.0, 0.0}, goal{5.0, 2.0, 0.0};
  const Path poses = drive(c, start, goal, 400);
  EXPECT_LE(distance(poses.back(), goal), 0.3);
  // Close to the straight line and at a sensible speed (4.5 m at <= 0.5 m/s: >= 90 steps).
  for (const Pose2& p : poses) EXPECT_NEAR(p.y, 2.0, 0.3);
  EXPECT_GE(poses.size(), 90u);
  EXPECT_LE(poses.size(), 200u);
}

TEST(MppiController, AllCollisionBatchReturnsStopWithoutNaN) {
  // Every cell is over the critical slope: every sample collides.
  const FlatWorld w(0.5f);
  const TerrainCostModel model(w.map, w.layers, CostParams{});
  const TrajectoryCost cost(model);
  MppiController c(cost, MppiParams{});
  const Pose2 pose{2.0, 2.0, 0.0}, goal{5.0, 2.0, 0.0};
  const Path reference{pose, goal};
  const MppiCommand cmd = c.computeCommand(pose, Twist{0.3, 0.1}, reference, goal);
  EXPECT_EQ(cmd.status, MppiStatus::kAllCollision);
  EXPECT_EQ(cmd.collision_free, 0);
  EXPECT_EQ(cmd.twist.v, 0.0);
  EXPECT_EQ(cmd.twist.w, 0.0);
  EXPECT_TRUE(std::isfinite(cmd.min_cost));
  EXPECT_TRUE(c.meanV().isFinite().all());
}

TEST(MppiController, SameSeedGivesTheSameCommands) {
  const FlatWorld w;
  const TerrainCostModel model(w.map, w.layers, CostParams{});
  const TrajectoryCost cost(model);
  MppiParams params;
  params.seed = 42;
  MppiController a(cost, params), b(cost, params);
  const Pose2 start{0.5, 1.0, 0.3}, goal{5.0, 3.0, 0.0};
  const Path pa = drive(a, start, goal, 60), pb = drive(b, start, goal, 60);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(pa[i].x, pb[i].x);
    EXPECT_EQ(pa[i].y, pb[i].y);
  }
  params.seed = 43;
  MppiController other(cost, params);
  const Path pc = drive(other, start, goal, 60);
  EXPECT_NE(pc[10].x, pa[10].x);
  // Two sample blocks on two threads: still deterministic for the seed.
  params.threads = 2;
  MppiController t1(cost, params), t2(cost, params);
  const Path q1 = drive(t1, start, goal, 30), q2 = drive(t2, start, goal, 30);
  ASSERT_EQ(q1.size(), q2.size());
  EXPECT_EQ(q1.back().x, q2.back().x);
}

TEST(MppiController, InvalidParametersGiveClearErrors) {
  const auto expectError = [](MppiParams p, const std::string& key) {
    try {
      p.validate();
      FAIL() << "accepted invalid " << key;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  MppiParams p;
  p.batch_size = 0;
  expectError(p, "batch_size");
  p = {};
  p.time_steps = -3;
  expectError(p, "time_steps");
  p = {};
  p.temperature = 0.0;
  expectError(p, "temperature");
  p = {};
  p.vx_std = std::nan("");
  expectError(p, "vx_std");
  p = {};
  p.limits.v_max_mps = -1.0;
  expectError(p, "v_max_mps");
  EXPECT_THROW(readMppiParams(ConfigNode::parse("batch_size: 0\n", "preset.yaml")), InputError);
  EXPECT_THROW(readMppiParams(ConfigNode::parse("temprature: 1\n", "preset.yaml")), InputError);
  EXPECT_EQ(readMppiParams(ConfigNode::parse("batch_size: 64\n", "p.yaml")).batch_size, 64);
  // The velocity limits are the robot's, not controller keys.
  EXPECT_THROW(readMppiParams(ConfigNode::parse("vx_max: 0.4\n", "p.yaml")), InputError);
}

}  // namespace
}  // namespace terranav
