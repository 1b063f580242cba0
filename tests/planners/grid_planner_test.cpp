// Grid A*, Theta* and Lazy Theta*: exact line of sight on crafted corner cases, MovingAI optimal
// lengths, any-angle lengths against a closed-form shortest path, and the status values.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/planners/global/grid/grid_planner.hpp"
#include "terranav/planners/global/grid/movingai.hpp"

namespace terranav {
namespace {

GridGeometry unitGeometry(int nx, int ny) {
  GridGeometry g;
  g.resolution = 1.0;
  g.size_x = nx;
  g.size_y = ny;
  return g;
}

CostGrid openGrid(int nx, int ny) {
  return uniformCostGrid(unitGeometry(nx, ny), MaskLayer::Ones(nx, ny));
}

// Blocks each cell with probability p_blocked (one draw per cell, row by row), then sets its
// cost to cost(ix, iy); the draws come in the order the tests' expectations were made with.
template <typename CostFn>
void scatterCells(CostGrid& grid, std::mt19937& rng, double p_blocked, CostFn cost) {
  std::bernoulli_distribution blocked(p_blocked);
  for (int iy = 0; iy < grid.geometry.size_y; ++iy)
    for (int ix = 0; ix < grid.geometry.size_x; ++ix) {
      grid.free(ix, iy) = blocked(rng) ? 0 : 1;
      grid.cost_per_m(ix, iy) = static_cast<float>(cost(ix, iy));
    }
}

std::string dataDir() { return std::string(TERRANAV_SOURCE_DIR) + "/tests/data/movingai/"; }

TEST(GridLineOfSight, OpenGridCostIsLength) {
  const CostGrid grid = openGrid(10, 10);
  const SegmentTrace t = traceSegment(grid, {0.5, 0.5}, {9.5, 9.5});
  EXPECT_TRUE(t.free);
  EXPECT_NEAR(t.cost, 9.0 * M_SQRT2, 1e-9);
}

TEST(GridLineOfSight, BlockedCellOnTheSegment) {
  CostGrid grid = openGrid(10, 10);
  grid.free(5, 5) = 0;
  EXPECT_FALSE(traceSegment(grid, {4.5, 5.5}, {6.5, 5.5}).free);
  EXPECT_TRUE(traceSegment(grid, {4.5, 4.5}, {6.5, 4.5}).free);
}

TEST(GridLineOfSight, ThroughAVertexNeedsBothSideCellsFree) {
  CostGrid grid = openGrid(10, 10);
  EXPECT_TRUE(traceSegment(grid, {4.5, 4.5}, {5.5, 5.5}).free);
  grid.free(5, 4) = 0;  // one side of the vertex (5, 5)
  EXPECT_FALSE(traceSegment(grid, {4.5, 4.5}, {5.5, 5.5}).free);
  EXPECT_FALSE(traceSegment(grid, {5.5, 5.5}, {4.5, 4.5}).free);
  // The segment (0.5, 0.5) -> (6.5, 3.5) crosses the vertex (2.5?, no): x = 0.5 + 6t,
  // y = 0.5 + 3t meets integer x and y together at t = 1/6 + k/3 ... (x, y) = (1.5, 1)? no:
  // it passes vertex (2.5, 1.5)? Only points with both coordinates integers count; the
  // segment (0.5, 0.5) -> (4.5, 2.5) has y integer at t = 0.25 (x = 1.5) and t = 0.75
  // (x = 3.5): no vertex, so cells beside it do not matter.
  CostGrid g2 = openGrid(10, 10);
  g2.free(2, 0) = 0;
  g2.free(2, 2) = 0;
  EXPECT_TRUE(traceSegment(g2, {0.5, 0.5}, {4.5, 2.5}).free);
  g2.free(2, 1) = 0;  // a crossed cell
  EXPECT_FALSE(traceSegment(g2, {0.5, 0.5}, {4.5, 2.5}).free);
}

TEST(GridLineOfSight, CrossedCellsAndCostIntegral) {
  // (0.5, 0.5) -> (2.5, 1.5) crosses (0,0), (1,0), (1,1), (2,1), a quarter of its length each.
  CostGrid grid = openGrid(4, 4);
  grid.free(2, 0) = 0;
  grid.free(0, 1) = 0;
  grid.cost_per_m(1, 0) = 3.0f;
  const SegmentTrace t = traceSegment(grid, {0.5, 0.5}, {2.5, 1.5});
  ASSERT_TRUE(t.free);
  EXPECT_NEAR(t.cost, std::sqrt(5.0) * 0.25 * (1 + 3 + 1 + 1), 1e-9);
  grid.free(1, 0) = 0;
  EXPECT_FALSE(traceSegment(grid, {0.5, 0.5}, {2.5, 1.5}).free);
  EXPECT_FALSE(traceSegment(grid, {0.5, 0.5}, {4.5, 1.5}).free) << "end point off the grid";
}

TEST(GridLineOfSight, AgreesWithDenseSamplingOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  CostGrid grid = openGrid(30, 30);
  std::uniform_real_distribution<double> c(1.0, 4.0);
  scatterCells(grid, rng, 0.08, [&](int, int) { return c(rng); });
  int free_count = 0, blocked_count = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    const int n = 200000;
    bool dense_free = true;
    double dense_cost = 0.0;
    const double len = (b - a).norm();
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d p = a + (b - a) * ((i + 0.5) / n);
      const int ix = static_cast<int>(p.x()), iy = static_cast<int>(p.y());
      if (!grid.free(ix, iy)) dense_free = false;
      dense_cost += grid.cost_per_m(ix, iy) * len / n;
    }
    const SegmentTrace t = traceSegment(grid, a, b);
    EXPECT_EQ(t.free, dense_free) << "segment " << a.transpose() << " -> " << b.transpose();
    if (t.free && dense_free) {
      EXPECT_NEAR(t.cost, dense_cost, 1e-3 * len);
    }
    (dense_free ? free_count : blocked_count)++;
  }
  EXPECT_GT(free_count, 20);
  EXPECT_GT(blocked_count, 20);
}

TEST(GridLineOfSight, CentreToCentreTraceAgreesWithTraceSegment) {
  std::mt19937 rng(11);
  GridGeometry geo = unitGeometry(40, 30);
  geo.resolution = 0.05;
  geo.origin = {-1.0, 2.0};
  CostGrid grid = uniformCostGrid(geo, MaskLayer::Ones(40, 30));
  std::uniform_real_distribution<double> c(1.0, 3.0);
  scatterCells(grid, rng, 0.05, [&](int, int) { return c(rng); });
  const PaddedCostField field(grid);
  std::uniform_int_distribution<int> ux(0, 39), uy(0, 29), small(-4, 4);
  int free_count = 0, blocked_count = 0, positive = 0, pruned = 0;
  for (int k = 0; k < 4000; ++k) {
    const int ax = ux(rng), ay = uy(rng);
    // Half the pairs short (many exact vertex crossings: 1:1, 1:3, 2:2 ...), half anywhere.
    int bx = k % 2 ? ux(rng) : std::clamp(ax + small(rng), 0, 39);
    int by = k % 2 ? uy(rng) : std::clamp(ay + small(rng), 0, 29);
    const SegmentTrace t = traceSegment(grid, geo.cellCenter({ax, ay}), geo.cellCenter({bx, by}));
    const double cost = field.centerSegmentCost(ax, ay, bx, by);
    ASSERT_EQ(t.free, std::isfinite(cost))
        << "(" << ax << "," << ay << ") -> (" << bx << "," << by << ")";
    if (!t.free) {
      ++blocked_count;
      continue;
    }
    ++free_count;
    EXPECT_NEAR(cost, t.cost, 1e-9 * (1.0 + t.cost));
    // A budget below the cost gives up; a budget at or above it does not.
    EXPECT_EQ(field.centerSegmentCost(ax, ay, bx, by, t.cost * (1.0 + 1e-9)), cost);
    if (t.cost > 0.0) {
      ++positive;
      if (!std::isfinite(field.centerSegmentCost(ax, ay, bx, by, 0.9 * t.cost))) ++pruned;
    }
  }
  EXPECT_GT(free_count, 500);
  EXPECT_GT(blocked_count, 500);
  EXPECT_EQ(pruned, positive) << "every budget below the cost must give up";
}

TEST(GridPlanner, AStarMatchesMovingAiOptimalLengths) {
  const MovingAiMap map = loadMovingAiMap(dataDir() + "small.map");
  const auto problems = loadMovingAiScenario(dataDir() + "small.scen");
  ASSERT_EQ(problems.size(), 8u);
  const CostGrid grid = uniformCostGrid(map.geometry, map.passable);
  GridPlanner planner(grid);
  for (const MovingAiProblem& p : problems) {
    const Eigen::Vector2d s = movingAiCellCenter(map, p.start_x, p.start_y);
    const Eigen::Vector2d g = movingAiCellCenter(map, p.goal_x, p.goal_y);
    const GridPlanResult astar = planner.plan(GridAlgorithm::kAStar, s, g);
    ASSERT_EQ(astar.status, PlanStatus::kSolved);
    EXPECT_NEAR(astar.length_m, p.optimal_length, 1e-6)
        << "problem " << p.start_x << "," << p.start_y << " -> " << p.goal_x << "," << p.goal_y;
    EXPECT_NEAR(astar.cost, astar.length_m, 1e-6);
    for (GridAlgorithm any : {GridAlgorithm::kThetaStar, GridAlgorithm::kLazyThetaStar}) {
      const GridPlanResult r = planner.plan(any, s, g);
      ASSERT_EQ(r.status, PlanStatus::kSolved) << toString(any);
      EXPECT_LE(r.length_m, astar.length_m + 1e-9) << toString(any);
      EXPECT_TRUE(std::isfinite(polylineCost(grid, r.points))) << toString(any);
      EXPECT_LT(r.points.size(), astar.points.size()) << toString(any);
    }
  }
}

TEST(GridPlanner, ThetaStarWithinOnePercentOfShortestAnyAngle) {
  // A wall [20, 21] x [0, 30] on a 40 x 40 map: the shortest path bends round the vertices
  // (20, 30) and (21, 30).
  CostGrid grid = openGrid(40, 40);
  for (int iy = 0; iy < 30; ++iy) grid.free(20, iy) = 0;
  const Eigen::Vector2d s(5.5, 5.5), g(35.5, 5.5);
  const double shortest =
      (Eigen::Vector2d(20, 30) - s).norm() + 1.0 + (g - Eigen::Vector2d(21, 30)).norm();
  GridPlanner planner(grid);
  const GridPlanResult astar = planner.plan(GridAlgorithm::kAStar, s, g);
  for (GridAlgorithm any : {GridAlgorithm::kThetaStar, GridAlgorithm::kLazyThetaStar}) {
    const GridPlanResult r = planner.plan(any, s, g);
    ASSERT_EQ(r.status, PlanStatus::kSolved);
    EXPECT_GE(r.length_m, shortest - 1e-9) << toString(any);
    EXPECT_LE(r.length_m, 1.01 * shortest) << toString(any);
    EXPECT_LE(r.length_m, astar.length_m) << toString(any);
  }
  // Without obstacles the any-angle path is the straight segment.
  const CostGrid open = openGrid(40, 40);
  GridPlanner open_planner(open);
  const GridPlanResult straight =
      open_planner.plan(GridAlgorithm::kThetaStar, {1.2, 3.7}, {38.9, 21.3});
  ASSERT_EQ(straight.status, PlanStatus::kSolved);
  EXPECT_EQ(straight.points.size(), 2u);
  EXPECT_NEAR(straight.length_m, (Eigen::Vector2d(38.9, 21.3) - Eigen::Vector2d(1.2, 3.7)).norm(),
              1e-9);
}

TEST(GridPlanner, ThetaStarAvoidsExpensiveTerrain) {
  // A band of cost 10 across the direct line; a detour through cost 1 is cheaper.
  CostGrid grid = openGrid(30, 30);
  for (int iy = 0; iy < 25; ++iy)
    for (int ix = 13; ix < 17; ++ix) grid.cost_per_m(ix, iy) = 10.0f;
  GridPlanner planner(grid);
  const Eigen::Vector2d s(2.5, 2.5), g(27.5, 2.5);
  const GridPlanResult r = planner.plan(GridAlgorithm::kThetaStar, s, g);
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_LT(r.cost, 25.0 + 4 * 9.0);  // cheaper than straight through the band
  EXPECT_NEAR(r.cost, polylineCost(grid, r.points), 1e-9);
  const GridPlanResult a = planner.plan(GridAlgorithm::kAStar, s, g);
  EXPECT_LE(r.cost, a.cost + 1e-9);
}

TEST(GridPlanner, ThetaStarNeverDearerThanAStarOnTerrainCosts) {
  // Smooth costs of 1.2 to 3.2 per metre with 3 % of the cells blocked, 20 random queries.
  std::mt19937 rng(3);
  CostGrid grid = openGrid(120, 120);
  scatterCells(grid, rng, 0.03, [](int ix, int iy) {
    return 2.2 + 0.6 * std::sin(ix / 9.0) + 0.4 * std::cos(iy / 7.0);
  });
  grid.c_min = grid.cost_per_m.minCoeff();
  GridPlanner planner(grid);
  std::uniform_real_distribution<double> u(0.5, 119.5);
  int queries = 0, cheaper = 0;
  while (queries < 20) {
    const Eigen::Vector2d s(u(rng), u(rng)), g(u(rng), u(rng));
    const GridPlanResult astar = planner.plan(GridAlgorithm::kAStar, s, g);
    if (astar.status != PlanStatus::kSolved) continue;  // start or goal on an obstacle
    ++queries;
    const GridPlanResult theta = planner.plan(GridAlgorithm::kThetaStar, s, g);
    ASSERT_EQ(theta.status, PlanStatus::kSolved);
    EXPECT_LE(theta.cost, astar.cost + 1e-9);
    EXPECT_NEAR(theta.cost, polylineCost(grid, theta.points), 1e-9);
    if (theta.cost < 0.99 * astar.cost) ++cheaper;
  }
  EXPECT_GE(cheaper, 10) << "any-angle paths should beat 8-connected ones on most queries";
}

TEST(GridPlanner, InvalidStartGoalAndNoPathAreStatuses) {
  CostGrid grid = openGrid(20, 20);
  grid.free(3, 3) = 0;
  for (int i = 10; i < 20; ++i) {
    grid.free(i, 10) = 0;
    grid.free(10, i) = 0;
  }
  GridPlanner planner(grid);
  for (GridAlgorithm a :
       {GridAlgorithm::kAStar, GridAlgorithm::kThetaStar, GridAlgorithm::kLazyThetaStar}) {
    EXPECT_EQ(planner.plan(a, {-1.0, 5.0}, {5.5, 5.5}).status, PlanStatus::kInvalidStart);
    EXPECT_EQ(planner.plan(a, {3.5, 3.5}, {5.5, 5.5}).status, PlanStatus::kInvalidStart);
    EXPECT_EQ(planner.plan(a, {5.5, 5.5}, {25.0, 5.0}).status, PlanStatus::kInvalidGoal);
    EXPECT_EQ(planner.plan(a, {5.5, 5.5}, {3.2, 3.9}).status, PlanStatus::kInvalidGoal);
    EXPECT_EQ(planner.plan(a, {5.5, 5.5}, {15.5, 15.5}).status, PlanStatus::kNoPath);
    EXPECT_EQ(planner.plan(a, {0.5, 0.5}, {9.5, 19.5}, [] { return true; }).status,
              PlanStatus::kSolved)
        << "short queries finish before the first poll";
  }
  const CostGrid big = openGrid(400, 400);
  GridPlanner big_planner(big);
  EXPECT_EQ(big_planner.plan(GridAlgorithm::kAStar, {0.5, 0.5}, {399.5, 250.5}, [] { return true; })
                .status,
            PlanStatus::kTimeout);
}

TEST(MovingAi, BadFilesNameTheLine) {
  const std::string path = ::testing::TempDir() + "/bad.map";
  {
    std::ofstream out(path);
    out << "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n";
  }
  try {
    loadMovingAiMap(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 6"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x"), std::string::npos) << e.what();
  }
  const MovingAiMap map = loadMovingAiMap(dataDir() + "small.map");
  EXPECT_EQ(map.geometry.size_x, 20);
  EXPECT_EQ(map.geometry.size_y, 14);
  // Row 1 from the top, column 4 is '@'; row 0 is open.
  EXPECT_EQ(map.passable(4, 14 - 1 - 1), 0);
  EXPECT_EQ(map.passable(4, 14 - 1 - 0), 1);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace terranav
