// The closed loop on small maps: a wall beyond the camera's first view is driven round once the
// map shows it, runs repeat for a seed, the route mode visits its waypoints in order, the
// planner's inpainting fills unknown cells from their known neighbours, MPPI leaves a collision
// state beside a wall when its preset says so, the robot turns round a wall end beside ground it
// has not seen, the live map knows every cell under a robot larger than the paper's, and bad
// options and goals are rejected by name.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/navigation/navigation_loop.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/terrain/footprint_disk.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

ControllerSetup setupOf(const std::string& preset, const RobotParams& robot) {
  return resolveController(loadControllerPreset(std::string(TERRANAV_SOURCE_DIR) +
                                                "/scenarios/controllers/" + preset + ".yaml"),
                           robot);
}

// 9 x 4 m of flat ground at 5 cm; with a wall, a 0.3 m high wall 0.2 m thick at x = 5 from
// y = 1.2 to the map's top edge, so the way round is below it.
ElevationMap wallMap(bool wall) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 180;
  g.size_y = 80;
  ElevationMap map(g, Eigen::MatrixXf::Zero(g.size_x, g.size_y));
  if (!wall) return map;
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (c.x() > 4.9 && c.x() < 5.1 && c.y() > 1.2) map.at(ix, iy) = 0.3f;
    }
  return map;
}

bool inWall(const Pose2& p) { return p.x > 4.9 && p.x < 5.1 && p.y > 1.2; }

NavigationWorld worldOf(const ElevationMap& truth, const ControllerSetup& setup) {
  NavigationWorld world;
  world.truth = &truth;
  world.robot = &setup.terrain.robot;
  world.planning = setup.terrain;
  return world;
}

struct LoopRun {
  NavigationResult result;
  bool first_map_knew_the_wall = false;
};

LoopRun runLoop(const ElevationMap& truth, const Pose2& start, const Path& waypoints,
                const std::string& planner, std::uint64_t seed, bool dwa = false,
                const std::string& mppi_preset = "terranav_sr",
                NavigationOptions options = NavigationOptions{}) {
  const ControllerSetup setup = setupOf(dwa ? "authors_st" : mppi_preset, RobotParams{});
  const NavigationWorld world = worldOf(truth, setup);
  options.planner = planner;
  options.seed = seed;
  options.time_limit_s = 120.0;
  const auto controller =
      dwa ? makeDwaLocalController("DWA", setup.terrain, dwaParamsFor(setup.terrain.robot))
          : makeMppiLocalController("MPPI-SR", setup, seed);
  LoopRun run;
  bool first = true;
  run.result =
      navigate(world, start, waypoints, *controller, options, [&](const NavigationSnapshot& s) {
        if (!first) return;
        first = false;
        const GridGeometry& g = s.live_map->geometry();
        for (int iy = 0; iy < g.size_y; ++iy)
          for (int ix = 0; ix < g.size_x; ++ix)
            if (s.live_map->isKnown(ix, iy) && s.live_map->at(ix, iy) > 0.1f)
              run.first_map_knew_the_wall = true;
      });
  return run;
}

TEST(NavigationLoop, GoesRoundAWallTheFirstMapDidNotShow) {
  const ElevationMap truth = wallMap(true);
  const LoopRun run = runLoop(truth, {0.5, 2.0, 0.0}, {{8.0, 2.0, 0.0}}, "thetastar", 3);
  EXPECT_FALSE(run.first_map_knew_the_wall);
  const NavigationResult& r = run.result;
  EXPECT_EQ(r.status, NavigationStatus::kReached) << toString(r.status);
  EXPECT_LE(r.final_distance_m, 0.15);
  bool went_below = false;
  for (const Pose2& p : r.trajectory) {
    EXPECT_FALSE(inWall(p)) << p.x << " " << p.y;
    if (std::abs(p.x - 5.0) < 0.2 && p.y < 1.2) went_below = true;
  }
  EXPECT_TRUE(went_below);
  EXPECT_GT(r.replans, 1);
  EXPECT_FALSE(r.updates.empty());
  // The live map grew while the robot drove.
  EXPECT_GT(r.updates.back().known_share, r.updates.front().known_share);
}

// Each replan that reveals the wall makes the way to the goal longer; the robot keeps advancing
// along each new path, which is progress. With an 8 s window this run ended stuck while progress
// was the best remaining distance so far (every longer path lost ground).
TEST(NavigationLoop, ProgressCountsAlongEachPathWhileItStands) {
  const ElevationMap truth = wallMap(true);
  NavigationOptions options;
  options.stuck_window_steps = 80;
  const NavigationResult r = runLoop(truth, {0.5, 2.0, 0.0}, {{8.0, 2.0, 0.0}}, "thetastar", 3,
                                     false, "terranav_sr", options)
                                 .result;
  EXPECT_EQ(r.status, NavigationStatus::kReached) << toString(r.status);
}

// The way from one side of a 0.3 m wall to the other turns round its end, 2.5 m up a 5 m wide
// map: the ground just behind the wall stays unseen until the robot is past the end, so for a
// while the footprint of every way on lies partly on cells the live map does not know.
TEST(NavigationLoop, TurnsRoundAWallEndBesideUnseenGround) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 160;
  g.size_y = 100;
  ElevationMap truth = makeFlatMap(g, 0.0);
  drawBox(truth, {{3.9, 0.0}, {4.1, 2.5}}, 0.3, HeightCombine::kMax);
  for (const char* preset : {"terranav_sr", "terranav_st"}) {
    const NavigationResult r =
        runLoop(truth, {1.5, 1.0, 0.0}, {{6.5, 1.0, 0.0}}, "thetastar", 1, false, preset).result;
    EXPECT_EQ(r.status, NavigationStatus::kReached) << preset << ": " << toString(r.status);
    for (const Pose2& p : r.trajectory) ASSERT_FALSE(p.x > 3.9 && p.x < 4.1 && p.y < 2.5);
  }
}

// The camera never sees the ground beside the robot: the footprint fill must cover the whole
// footprint of a robot larger than the paper's (0.3 m here against its 0.2 m), at every update.
TEST(NavigationLoop, TheLiveMapKnowsEveryCellUnderTheRobot) {
  const ElevationMap truth = wallMap(false);
  const ControllerSetup setup = setupOf("terranav_sr", RobotParams{});
  ASSERT_GT(setup.terrain.robot.footprint_radius_m, 0.25);
  const NavigationWorld world = worldOf(truth, setup);
  NavigationOptions options;
  options.time_limit_s = 30.0;
  const auto controller = makeMppiLocalController("MPPI-SR", setup, 1);
  int updates = 0, unknown_under_robot = 0;
  const NavigationResult r = navigate(
      world, {0.5, 2.0, 0.0}, {{6.0, 1.0, 0.0}}, *controller, options,
      [&](const NavigationSnapshot& s) {
        ++updates;
        const Pose2 pose = s.trajectory->empty() ? Pose2{0.5, 2.0, 0.0} : s.trajectory->back();
        for (const CellIndex& c : diskCells(s.live_map->geometry(), pose.position(),
                                            setup.terrain.robot.footprint_radius_m))
          if (!s.live_map->isKnown(c.ix, c.iy)) ++unknown_under_robot;
      });
  EXPECT_EQ(r.status, NavigationStatus::kReached) << toString(r.status);
  EXPECT_GT(updates, 3);
  EXPECT_EQ(unknown_under_robot, 0);
}

TEST(NavigationLoop, MppiLocalControllerEscapesBesideAWallWhenItsPresetSaysSo) {
  const ElevationMap truth = wallMap(true);
  ControllerSetup setup = setupOf("table2_st", RobotParams{});
  ASSERT_GT(setup.mppi.escape_distance, 0.0);
  // West of the wall, facing away from it: the nearest pose whose state is a collision (the
  // footprint reaches the wall's untraversable band) without standing on the band itself.
  const TerrainModel model(truth, setup.terrain);
  Pose2 beside{4.9, 2.0, M_PI};
  while (beside.x > 3.0 && !(model.costModel().stateAt(beside.x, beside.y).collision &&
                             model.costModel().clearanceAt(beside.x, beside.y) > 0.0f))
    beside.x -= 0.05;
  ASSERT_GT(beside.x, 3.0);
  const Pose2 goal{1.0, 2.0, M_PI};
  const auto command = [&](const ControllerSetup& s) {
    const auto controller = makeMppiLocalController("MPPI-ST", s, 1);
    controller->setMap(truth);
    return controller->computeCommand(beside, Twist{}, Path{beside, goal}, goal);
  };
  const LocalCommand escaping = command(setup);
  EXPECT_TRUE(escaping.escaping);
  EXPECT_FALSE(escaping.blocked);
  EXPECT_GT(escaping.twist.v, 0.0);
  setup.mppi.escape_distance = 0.0;
  const LocalCommand stopped = command(setup);
  EXPECT_FALSE(stopped.escaping);
  EXPECT_TRUE(stopped.blocked);
}

TEST(NavigationLoop, SameSeedSameTrajectory) {
  const ElevationMap truth = wallMap(true);
  const Pose2 start{0.5, 2.0, 0.0};
  const Path goal{{3.5, 0.8, 0.0}};
  const NavigationResult a = runLoop(truth, start, goal, "thetastar", 5).result;
  const NavigationResult b = runLoop(truth, start, goal, "thetastar", 5).result;
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size());
  for (std::size_t i = 0; i < a.trajectory.size(); ++i) {
    EXPECT_EQ(a.trajectory[i].x, b.trajectory[i].x);
    EXPECT_EQ(a.trajectory[i].y, b.trajectory[i].y);
    EXPECT_EQ(a.trajectory[i].yaw, b.trajectory[i].yaw);
  }
  EXPECT_EQ(a.status, NavigationStatus::kReached);
}

TEST(NavigationLoop, RouteModeVisitsTheWaypointsInOrder) {
  const ElevationMap truth = wallMap(false);
  const Path waypoints{{3.0, 2.0, 0.0}, {3.0, 0.8, 0.0}, {1.0, 1.0, 0.0}};
  const NavigationResult r = runLoop(truth, {0.5, 2.0, 0.0}, waypoints, "route", 1).result;
  EXPECT_EQ(r.status, NavigationStatus::kReached) << toString(r.status);
  EXPECT_EQ(r.waypoints_reached, 3);
  // Each waypoint was passed within the tolerance, in order.
  std::size_t next = 0;
  for (const Pose2& p : r.trajectory)
    if (next < waypoints.size() && distance(p, waypoints[next]) <= 0.15) ++next;
  EXPECT_EQ(next, waypoints.size());
}

// A brick across the straight line to the goal, with room on both sides.
ElevationMap brickMap() {
  ElevationMap map = wallMap(false);
  const GridGeometry& g = map.geometry();
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d c = g.cellCenter({ix, iy});
      if (c.x() > 3.0 && c.x() < 3.2 && std::abs(c.y() - 2.0) < 0.2) map.at(ix, iy) = 0.15f;
    }
  return map;
}

TEST(NavigationLoop, DwaFollowsTheLineOnFlatGround) {
  const ElevationMap truth = wallMap(false);
  const NavigationResult r =
      runLoop(truth, {0.5, 2.0, 0.0}, {{4.0, 2.0, 0.0}}, "route", 1, true).result;
  EXPECT_EQ(r.status, NavigationStatus::kReached) << toString(r.status);
}

TEST(NavigationLoop, DwaStopsInFrontOfABrickOnTheLine) {
  const ElevationMap truth = brickMap();
  const NavigationResult r =
      runLoop(truth, {0.5, 2.0, 0.0}, {{6.0, 2.0, 0.0}}, "route", 1, true).result;
  EXPECT_NE(r.status, NavigationStatus::kReached);
  const Pose2& end = r.trajectory.back();
  EXPECT_GT(end.x, 2.0) << "stopped long before the brick";
  EXPECT_LT(end.x, 3.0) << "passed the brick";
  for (const Pose2& p : r.trajectory) EXPECT_LT(p.x, 3.0 - 0.1);
}

TEST(NavigationLoop, InpaintingFillsUnknownCellsFromKnownNeighbours) {
  GridGeometry g;
  g.resolution = 1.0;
  g.size_x = 5;
  g.size_y = 1;
  Eigen::MatrixXf h(5, 1);
  const float nan = std::nanf("");
  h << 1.0f, nan, nan, nan, 3.0f;
  const ElevationMap filled = inpaintUnknown(ElevationMap(g, h));
  EXPECT_FLOAT_EQ(filled.at(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(filled.at(4, 0), 3.0f);
  EXPECT_FLOAT_EQ(filled.at(1, 0), 1.0f);  // first ring: its only known neighbour
  EXPECT_FLOAT_EQ(filled.at(3, 0), 3.0f);
  EXPECT_FLOAT_EQ(filled.at(2, 0), 2.0f);  // second ring: the mean of both sides
  EXPECT_EQ(inpaintUnknown(ElevationMap(g, Eigen::MatrixXf::Constant(5, 1, nan))).knownCount(), 5);
}

TEST(NavigationLoop, InpaintingContinuesSlopesWithinTheKnownHeights) {
  GridGeometry g;
  g.resolution = 1.0;
  g.size_x = 6;
  g.size_y = 1;
  const float nan = std::nanf("");
  Eigen::MatrixXf h(6, 1);
  h << 0.0f, 1.0f, 2.0f, nan, nan, 5.0f;  // a ramp, a gap, a higher cell
  ElevationMap filled = inpaintUnknown(ElevationMap(g, h));
  EXPECT_FLOAT_EQ(filled.at(3, 0), 3.0f);  // the ramp runs on
  EXPECT_FLOAT_EQ(filled.at(4, 0), 5.0f);  // the far side's edge cell: its own height
  h << 0.0f, 1.0f, 2.0f, nan, nan, nan;
  filled = inpaintUnknown(ElevationMap(g, h));
  for (int ix = 3; ix < 6; ++ix) EXPECT_FLOAT_EQ(filled.at(ix, 0), 2.0f) << ix;  // clamped
}

TEST(NavigationLoop, TheRecoveryBacksUpOnlyOverSeenValidGround) {
  // Flat ground with a 0.3 m drop for x < 0.7 behind a robot facing +x. Backing up must not
  // bring its footprint over the edge, nor onto ground the live map has not seen.
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 40;
  ElevationMap map(g, Eigen::MatrixXf::Zero(g.size_x, g.size_y));
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      if (g.cellCenter({ix, iy}).x() < 0.7) map.at(ix, iy) = -0.3f;
  const TerrainSetup setup = setupOf("terranav_sr", RobotParams{}).terrain;
  const double r = setup.robot.footprint_radius_m;
  MaskLayer unseen = MaskLayer::Zero(g.size_x, g.size_y);
  const TerrainPlanningContext terrain(map, setup, unseen, 2.0);
  EXPECT_TRUE(clearBehind(terrain, map, {1.5, 1.0, 0.0}, 0.15));
  // 0.15 m back from 0.05 m beyond the edge plus the footprint radius: over the edge.
  EXPECT_FALSE(clearBehind(terrain, map, {0.75 + r, 1.0, 0.0}, 0.15));
  // 0.05 m back from 0.35 m beyond it: clear.
  EXPECT_TRUE(clearBehind(terrain, map, {1.05 + r, 1.0, 0.0}, 0.05));
  // Unseen ground behind counts as blocked, whatever the filled map guesses there.
  ElevationMap live = map;
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      if (g.cellCenter({ix, iy}).x() < 1.45) {
        unseen(ix, iy) = 1;
        live.at(ix, iy) = std::nanf("");
      }
  const TerrainPlanningContext partly_seen(map, setup, unseen, 2.0);
  EXPECT_FALSE(clearBehind(partly_seen, live, {1.5, 1.0, 0.0}, 0.15));
}

TEST(NavigationLoop, RejectsBadOptionsAndGoalsByName) {
  NavigationOptions o;
  o.control_dt_s = 0.0;
  EXPECT_THROW(
      try { o.validate(); } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("control_dt_s"), std::string::npos);
        throw;
      },
      InputError);
  o = NavigationOptions{};
  o.time_limit_s = std::nan("");
  EXPECT_THROW(o.validate(), InputError);
  o = NavigationOptions{};
  o.command_delay_s = o.control_dt_s;  // a command that never acts within its period
  EXPECT_THROW(o.validate(), InputError);
  const ElevationMap truth = wallMap(false);
  try {
    runLoop(truth, {0.5, 2.0, 0.0}, {{50.0, 2.0, 0.0}}, "thetastar", 1);
    ADD_FAILURE() << "a goal off the map was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terranav
