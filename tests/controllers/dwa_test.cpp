// DWA controller: follows a straight and an L-shaped path on a free map, stops in front of a
// brick that the path runs through, is deterministic, stops when enclosed, and reads its YAML
// strictly.

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../terrain/test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/term_kernels.hpp"
#include "terranav/planners/local/dwa.hpp"

namespace terranav {
namespace {

constexpr double kResolutionM = 0.05;

/// A free obstacle map of size_x_m x size_y_m with its minimum corner at the origin.
struct ObstacleMap {
  GridGeometry geometry;
  MaskLayer free;
  ObstacleMap(double size_x_m, double size_y_m) {
    geometry.resolution = kResolutionM;
    geometry.size_x = static_cast<int>(std::lround(size_x_m / kResolutionM));
    geometry.size_y = static_cast<int>(std::lround(size_y_m / kResolutionM));
    free = MaskLayer::Ones(geometry.size_x, geometry.size_y);
  }
  /// Blocks the cells whose centres lie in [x0, x1] x [y0, y1].
  void block(double x0, double y0, double x1, double y1) {
    for (int ix = 0; ix < geometry.size_x; ++ix) {
      for (int iy = 0; iy < geometry.size_y; ++iy) {
        const Eigen::Vector2d c = geometry.cellCenter({ix, iy});
        if (c.x() >= x0 && c.x() <= x1 && c.y() >= y0 && c.y() <= y1) free(ix, iy) = 0;
      }
    }
  }
};

/// Poses and commands of a closed loop.
struct ClosedLoop {
  Path poses;
  std::vector<DwaCommand> commands;
};

/// Closed loop with the shared unicycle at 10 Hz until `steps` or within stop_m of the goal.
ClosedLoop drive(DwaController& dwa, Pose2 pose, const Path& path, int steps, double stop_m = 0.1) {
  ClosedLoop run{{pose}, {}};
  Twist velocity;
  for (int i = 0; i < steps && distance(pose, path.back()) > stop_m; ++i) {
    const DwaCommand cmd = dwa.computeCommand(pose, velocity, path, path.back());
    EXPECT_TRUE(std::isfinite(cmd.twist.v) && std::isfinite(cmd.twist.w));
    velocity = cmd.twist;
    pose = DiffDriveModel::step(pose, velocity, 0.1);
    run.poses.push_back(pose);
    run.commands.push_back(cmd);
  }
  return run;
}

/// Distance from a pose to a polyline.
double distanceToPath(const Pose2& p, const Path& path) {
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
    best = std::min(best, kernels::pointSegmentDistance2(p.x, p.y, path[i].x, path[i].y, dx, dy,
                                                         1.0 / (dx * dx + dy * dy)));
  }
  return std::sqrt(best);
}

TEST(DwaController, StraightPathOnFreeMapReachesTheGoal) {
  const ObstacleMap map(6.0, 3.0);
  DwaController dwa{DwaParams{}};
  dwa.setMap(map.geometry, map.free);
  const Path path{{0.5, 1.5, 0.0}, {5.0, 1.5, 0.0}};
  const ClosedLoop run = drive(dwa, path.front(), path, 400);
  EXPECT_LE(distance(run.poses.back(), path.back()), 0.3);
  for (const Pose2& p : run.poses) EXPECT_NEAR(p.y, 1.5, 0.05);
  // 4.5 m at <= 0.5 m/s takes >= 90 steps; a sensible speed keeps it well under 200.
  EXPECT_GE(run.poses.size(), 90u);
  EXPECT_LE(run.poses.size(), 200u);
  for (const DwaCommand& c : run.commands) EXPECT_EQ(c.status, DwaStatus::kOk);
}

TEST(DwaController, LShapedPathTurnsTheCorner) {
  const ObstacleMap map(4.0, 4.0);
  DwaController dwa{DwaParams{}};
  dwa.setMap(map.geometry, map.free);
  const Path path{{0.5, 0.5, 0.0}, {3.0, 0.5, M_PI_2}, {3.0, 3.0, M_PI_2}};
  const ClosedLoop run = drive(dwa, path.front(), path, 400);
  EXPECT_LE(distance(run.poses.back(), path.back()), 0.3);
  double worst = 0.0;
  for (const Pose2& p : run.poses) worst = std::max(worst, distanceToPath(p, path));
  EXPECT_LE(worst, 0.3);
  // It drove up the second leg, heading along it.
  EXPECT_NEAR(wrapAngle(run.poses.back().yaw - M_PI_2), 0.0, 0.3);
}

TEST(DwaController, StopsInFrontOfABrickAcrossThePath) {
  // The path runs straight through the brick (a planner that does not know it). There is room
  // to pass on either side, but leaving the path costs more than the progress would gain, so
  // DWA stops in front of it: the paper's "DWA stops at a brick".
  ObstacleMap map(3.5, 3.0);
  const double bx0 = 2.0, bx1 = 2.2, by0 = 1.3, by1 = 1.7;
  map.block(bx0, by0, bx1, by1);
  const DwaParams params;
  DwaController dwa(params);
  dwa.setMap(map.geometry, map.free);
  const Path path{{0.5, 1.5, 0.0}, {3.2, 1.5, 0.0}};
  const ClosedLoop run = drive(dwa, path.front(), path, 300);
  const auto toBrick = [&](const Pose2& p) {
    return std::hypot(std::max({bx0 - p.x, 0.0, p.x - bx1}), std::max({by0 - p.y, 0.0, p.y - by1}));
  };
  for (const Pose2& p : run.poses) EXPECT_GE(toBrick(p), params.robot_radius_m);
  const Pose2& last = run.poses.back();
  EXPECT_LT(last.x, bx0);                       // in front of it
  EXPECT_LT(toBrick(last), 0.3);                // after driving up to it
  EXPECT_GT(distance(last, path.back()), 0.3);  // and not at the goal
  EXPECT_LT(std::abs(run.commands.back().twist.v), 0.02);
  EXPECT_LT(std::abs(run.commands.back().twist.w), 0.2);
}

TEST(DwaController, SameInputsGiveTheSameCommands) {
  const ObstacleMap map(4.0, 4.0);
  DwaController a{DwaParams{}}, b{DwaParams{}};
  a.setMap(map.geometry, map.free);
  b.setMap(map.geometry, map.free);
  const Path path{{0.5, 0.5, 0.0}, {3.0, 0.5, 0.0}, {3.0, 3.0, 0.0}};
  const ClosedLoop ra = drive(a, {0.6, 0.7, 0.4}, path, 80),
                   rb = drive(b, {0.6, 0.7, 0.4}, path, 80);
  ASSERT_EQ(ra.commands.size(), rb.commands.size());
  for (std::size_t i = 0; i < ra.commands.size(); ++i) {
    EXPECT_EQ(ra.commands[i].twist.v, rb.commands[i].twist.v);
    EXPECT_EQ(ra.commands[i].twist.w, rb.commands[i].twist.w);
    EXPECT_EQ(ra.commands[i].best_score, rb.commands[i].best_score);
  }
  // No state carries over between steps: repeating a step repeats its command.
  const DwaCommand again = a.computeCommand(ra.poses[40], ra.commands[39].twist, path, path.back());
  EXPECT_EQ(again.twist.v, ra.commands[40].twist.v);
  EXPECT_EQ(again.twist.w, ra.commands[40].twist.w);
}

TEST(DwaController, EnclosedRobotGetsNoValidTrajectory) {
  // A ring of blocked cells 0.1 m around the robot, closer than its 0.15 m radius.
  ObstacleMap map(2.0, 2.0);
  map.block(0.85, 0.85, 1.15, 1.15);
  map.free.block(18, 18, 4, 4).setOnes();
  const Pose2 pose{1.0, 1.0, 0.0};
  const Path path{pose, {1.8, 1.0, 0.0}};
  DwaController dwa{DwaParams{}};
  dwa.setMap(map.geometry, map.free);
  const DwaCommand cmd = dwa.computeCommand(pose, Twist{0.2, 0.1}, path, path.back());
  EXPECT_EQ(cmd.status, DwaStatus::kNoValidTrajectory);
  EXPECT_STREQ(toString(cmd.status), "no_valid_trajectory");
  EXPECT_EQ(cmd.valid_samples, 0);
  EXPECT_EQ(cmd.twist.v, 0.0);
  EXPECT_EQ(cmd.twist.w, 0.0);
  // Without the ring the same step is admissible.
  map.free.setOnes();
  dwa.setMap(map.geometry, map.free);
  const DwaCommand open = dwa.computeCommand(pose, Twist{0.2, 0.1}, path, path.back());
  EXPECT_EQ(open.status, DwaStatus::kOk);
  EXPECT_EQ(open.valid_samples, 400);
  EXPECT_GT(open.twist.v, 0.0);
  // Without a map every state is off the map.
  DwaController no_map{DwaParams{}};
  EXPECT_EQ(no_map.computeCommand(pose, Twist{}, path, path.back()).status,
            DwaStatus::kNoValidTrajectory);
}

TEST(DwaParams, ReadsAValidMappingAndRejectsBadKeysAndValues) {
  const DwaParams p = readDwaParams(
      ConfigNode::parse("sim_time_s: 2.0\nv_samples: 7\nw_samples: 9\nobstacle_scale: 0.5\n"
                        "forward_point_distance_m: 0.4\n",
                        "dwa.yaml"));
  EXPECT_DOUBLE_EQ(p.sim_time_s, 2.0);
  EXPECT_EQ(p.v_samples, 7);
  EXPECT_EQ(p.w_samples, 9);
  EXPECT_DOUBLE_EQ(p.obstacle_scale, 0.5);
  EXPECT_DOUBLE_EQ(p.forward_point_distance_m, 0.4);
  EXPECT_DOUBLE_EQ(p.path_dist_scale, DwaParams{}.path_dist_scale);  // absent keys keep defaults
  std::ostringstream written;
  writeDwaParams(p, written, "");
  const DwaParams back = readDwaParams(ConfigNode::parse(written.str(), "written.yaml"));
  EXPECT_EQ(back.w_samples, 9);
  EXPECT_DOUBLE_EQ(back.forward_point_distance_m, 0.4);

  const auto read = [](const std::string& text) {
    return inputErrorOf([&] { readDwaParams(ConfigNode::parse(text, "dwa.yaml")); });
  };
  expectMentions(read("sim_tme_s: 1.0\n"), {"dwa.yaml", "sim_tme_s", "sim_time_s", "v_samples"});
  expectMentions(read("sim_time_s: -1.5\n"), {"dwa.yaml", "sim_time_s", "-1.5"});
  expectMentions(read("v_samples: 0\n"), {"v_samples", "0"});
  expectMentions(read("obstacle_scale: .nan\n"), {"obstacle_scale", "nan"});
  expectMentions(read("sim_dt_s: 2.0\n"), {"sim_dt_s", "2", "sim_time_s"});
  // The velocity limits are the robot's, not DWA keys.
  expectMentions(read("v_max_mps: 0.4\n"), {"v_max_mps"});

  DwaParams bad;
  bad.robot_radius_m = std::nan("");
  expectMentions(inputErrorOf([&] { DwaController{bad}; }), {"robot_radius_m", "nan"});
  bad = {};
  bad.limits.w_max_radps = 0.0;
  expectMentions(inputErrorOf([&] { bad.validate("preset.yaml"); }),
                 {"preset.yaml", "w_max_radps", "0"});
}

}  // namespace
}  // namespace terranav
