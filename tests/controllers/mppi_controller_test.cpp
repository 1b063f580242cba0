// MPPI controller: reaches a goal on flat ground, keeps its footprint on the map, stops when
// every sample collides, leaves a collision state beside a wall when told to escape, is
// deterministic for a seed, and rejects invalid parameters.

#include <cmath>
#include <vector>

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

/// FlatWorld with a wall: every cell from x = 3 m on is untraversable, and the clearance of a
/// cell is its distance to the first wall cell.
struct WallWorld : FlatWorld {
  WallWorld() {
    for (int ix = 0; ix < 120; ++ix) {
      const bool wall = ix >= 60;
      layers.traversable.row(ix).setConstant(wall ? 0 : 1);
      layers.distance_to_untraversable_m.row(ix).setConstant(wall ? 0.0f : (60 - ix) * 0.05f);
    }
  }
};

CostParams slopeTraversability() {
  CostParams p;
  p.method = TerrainMethod::kSlopeTraversability;
  return p;
}

/// Whether the trajectory through `xs`, `ys` from (x0, y0) counts as a collision, escaping
/// `escape_m` from the start.
bool collides(const TrajectoryCost& cost, double x0, double y0, const std::vector<double>& xs,
              const std::vector<double>& ys, double escape_m) {
  std::vector<Pose2> states;
  for (std::size_t i = 0; i < xs.size(); ++i) states.push_back({xs[i], ys[i], 0.0});
  const std::vector<Twist> controls(states.size(), Twist{0.3, 0.0});
  const Path reference{{x0, y0, 0.0}, {0.5, y0, 0.0}};
  CostContext context{&reference, reference.back(), 0.1, escape_m, {x0, y0, 0.0}};
  return cost.evaluate(states, controls, context).collision;
}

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

TEST(MppiController, KeepsTheFootprintOnTheMapWhenTheGoalLiesAtItsEdge) {
  // The goal sits in the map's corner, 0.05 m from both edges: the 0.3 m footprint may not
  // follow it there, so the robot stops short, its whole disk still on the map.
  const FlatWorld w;
  const TerrainCostModel model(w.map, w.layers, CostParams{});
  const TrajectoryCost cost(model);
  MppiController c(cost, MppiParams{});
  const Pose2 goal{5.95, 3.95, 0.0};
  const Path poses = drive(c, {4.0, 2.5, 0.0}, goal, 300);
  for (const Pose2& p : poses) {
    EXPECT_LT(p.x, 5.7) << p.y;  // cells whose disk reaches past x = 6 m start at 5.7 m
    EXPECT_LT(p.y, 3.7) << p.x;
  }
  EXPECT_LT(distance(poses.back(), goal), 0.6);  // it did drive there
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

TEST(TrajectoryCostEscape, OnlyLeadingStatesNearTheStartAndNoCloserToTheWallAreForgiven) {
  const WallWorld w;
  const TerrainCostModel model(w.map, w.layers, slopeTraversability());
  const TrajectoryCost cost(model);
  // The start 0.2 m from the wall, inside the 0.3 m footprint radius: a collision state.
  const double x0 = 2.8, y0 = 2.0;
  ASSERT_TRUE(model.stateAt(x0, y0).collision);
  ASSERT_GT(model.clearanceAt(x0, y0), 0.0f);
  std::vector<double> away, toward, along, back, ys(10, y0), ys_along;
  for (int i = 1; i <= 10; ++i) {
    away.push_back(x0 - 0.05 * i);
    toward.push_back(x0 + 0.015 * i);
    along.push_back(x0);
    ys_along.push_back(y0 + 0.1 * i);
    back.push_back(i <= 5 ? x0 - 0.05 * i : x0 - 0.25 + 0.07 * (i - 5));
  }
  // Without the escape every trajectory from here collides.
  EXPECT_TRUE(collides(cost, x0, y0, away, ys, 0.0));
  // Leaving the wall: the leading states no closer to it are forgiven, then it is free.
  EXPECT_FALSE(collides(cost, x0, y0, away, ys, 0.2));
  // Closer to the wall, along it beyond the escape distance, or back into the band after a
  // free state: collisions.
  EXPECT_TRUE(collides(cost, x0, y0, toward, ys, 0.2));
  EXPECT_TRUE(collides(cost, x0, y0, along, ys_along, 0.2));
  EXPECT_TRUE(collides(cost, x0, y0, back, ys, 0.2));
}

TEST(MppiController, EscapesFromACollisionStateBesideAWallButNotFromAWallCell) {
  const WallWorld w;
  const TerrainCostModel model(w.map, w.layers, slopeTraversability());
  const TrajectoryCost cost(model);
  const Pose2 goal{0.5, 2.0, M_PI};
  const auto step = [&](double escape_distance, const Pose2& pose) {
    MppiParams params;
    params.escape_distance = escape_distance;
    MppiController c(cost, params);
    return c.computeCommand(pose, Twist{}, Path{pose, goal}, goal);
  };
  // Facing away from the wall, 0.2 m from it.
  const Pose2 beside{2.8, 2.0, M_PI};
  const MppiCommand stopped = step(0.0, beside);
  EXPECT_EQ(stopped.status, MppiStatus::kAllCollision);
  EXPECT_FALSE(stopped.escaping);
  const MppiCommand escaping = step(0.3, beside);
  EXPECT_EQ(escaping.status, MppiStatus::kOk);
  EXPECT_TRUE(escaping.escaping);
  EXPECT_GT(escaping.collision_free, 0);
  EXPECT_GT(escaping.twist.v, 0.0);
  // On a wall cell a wheel may hang over the edge: no escape.
  const MppiCommand on_wall = step(0.3, Pose2{3.1, 2.0, M_PI});
  EXPECT_EQ(on_wall.status, MppiStatus::kAllCollision);
  EXPECT_FALSE(on_wall.escaping);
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
  p.escape_distance = -0.1;
  expectError(p, "escape_distance");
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
