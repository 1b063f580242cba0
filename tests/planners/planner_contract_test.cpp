// The contract every registered planner (grid and OMPL) passes: solves an open map; reports no
// path or timeout on a blocked map within its limit plus slack; never returns a path through an
// untraversable or unknown cell (dense independent re-check); invalid start or goal are
// statuses; repeatable with a fixed seed (two forked runs from the same process state with an
// iteration budget instead of a clock).

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"
#include "terranav/terrain/map_io.hpp"

#include "../terrain/test_support.hpp"

namespace terranav {
namespace {

// 4 m x 4 m flat map at 5 cm; `wall` adds a 0.5 m high wall across the whole map at x = 2 m.
std::unique_ptr<TerrainPlanningContext> makeContext(bool wall, bool unknown_patch) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 80;
  g.size_y = 80;
  ElevationMap map(g, Eigen::MatrixXf::Zero(80, 80));
  if (wall)
    for (int iy = 0; iy < 80; ++iy)
      for (int ix = 38; ix < 42; ++ix) map.at(ix, iy) = 0.5f;
  if (unknown_patch)  // unknown block in the middle of the direct line
    for (int iy = 30; iy < 50; ++iy)
      for (int ix = 30; ix < 50; ++ix) map.at(ix, iy) = NAN;
  return std::make_unique<TerrainPlanningContext>(std::move(map), TerrainSetup{});
}

// Independent dense re-check: every point every 1/10 cell lies in a known cell whose
// heading-independent validity holds.
bool denseRecheck(const TerrainPlanningContext& ctx, const Path& path) {
  const GridGeometry& g = ctx.map().geometry();
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector2d a = path[i - 1].position(), b = path[i].position();
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / (0.1 * g.resolution))));
    for (int k = 0; k <= n; ++k) {
      const auto c = g.cellAt(a + (b - a) * (static_cast<double>(k) / n));
      if (!c || !ctx.map().isKnown(c->ix, c->iy) || !ctx.validity().baseMask()(c->ix, c->iy) ||
          !ctx.layers().traversable(c->ix, c->iy))
        return false;
    }
  }
  return true;
}

class PlannerContract : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    // OMPL draws its seed lazily on first use; fixing it here, before any fork, makes the forked
    // children of RepeatableWithAFixedSeed start from one state even when this test runs alone
    // (ignored, with the state already drawn, when an earlier test in the process used OMPL).
    ompl::RNG::setSeed(1);
    open_ = makeContext(false, false).release();
    blocked_ = makeContext(true, false).release();
    patch_ = makeContext(false, true).release();
  }
  static void TearDownTestSuite() {
    delete open_;
    delete blocked_;
    delete patch_;
  }
  PlanRequest request(double x0, double y0, double x1, double y1, double limit) const {
    PlanRequest r;
    r.planner = GetParam();
    r.start = {x0, y0, 0.0};
    r.goal = {x1, y1, 0.0};
    r.time_limit_s = limit * testTimeScale();
    return r;
  }
  static TerrainPlanningContext* open_;
  static TerrainPlanningContext* blocked_;
  static TerrainPlanningContext* patch_;
};
TerrainPlanningContext* PlannerContract::open_ = nullptr;
TerrainPlanningContext* PlannerContract::blocked_ = nullptr;
TerrainPlanningContext* PlannerContract::patch_ = nullptr;

TEST_P(PlannerContract, SolvesAnOpenMap) {
  const PlanResult r = planPath(*open_, request(0.6, 0.6, 3.4, 3.3, 1.0));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << summary(r);
  ASSERT_GE(r.path.size(), 2u);
  for (const Pose2& p : r.path) ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << summary(r);
  EXPECT_NEAR(r.path.front().x, 0.6, 1e-9);
  EXPECT_NEAR(r.path.back().x, 3.4, 1e-9);
  EXPECT_TRUE(r.metrics.valid) << summary(r);
  EXPECT_TRUE(denseRecheck(*open_, r.path));
  const double straight = std::hypot(2.8, 2.7);
  EXPECT_GE(r.metrics.length_m, straight - 1e-6);
  EXPECT_GE(r.metrics.cost, straight - 1e-6) << "cost >= c_min * length";
}

TEST_P(PlannerContract, NoPathOrTimeoutOnABlockedMap) {
  const double limit = 0.5;
  const PlanResult r = planPath(*blocked_, request(0.6, 2.0, 3.4, 2.0, limit));
  EXPECT_TRUE(r.status == PlanStatus::kNoPath || r.status == PlanStatus::kTimeout) << summary(r);
  EXPECT_TRUE(r.path.empty());
  EXPECT_LT(r.time_s, limit * testTimeScale() + 2.0) << "limit plus slack";
}

TEST_P(PlannerContract, NeverThroughUnknownOrUntraversableCells) {
  const PlanResult r = planPath(*patch_, request(0.6, 0.6, 3.4, 3.4, 1.0));
  ASSERT_EQ(r.status, PlanStatus::kSolved) << summary(r);
  EXPECT_TRUE(denseRecheck(*patch_, r.path));
  EXPECT_TRUE(r.metrics.valid);
}

TEST_P(PlannerContract, InvalidStartAndGoalAreStatuses) {
  EXPECT_EQ(planPath(*open_, request(-1.0, 1.0, 3.0, 3.0, 0.2)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(planPath(*blocked_, request(2.0, 2.0, 3.4, 2.0, 0.2)).status,
            PlanStatus::kInvalidStart);
  EXPECT_EQ(planPath(*open_, request(1.0, 1.0, 4.5, 3.0, 0.2)).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(planPath(*blocked_, request(0.6, 2.0, 2.0, 2.0, 0.2)).status, PlanStatus::kInvalidGoal);
  EXPECT_EQ(planPath(*patch_, request(0.6, 0.6, 2.0, 2.0, 0.2)).status, PlanStatus::kInvalidGoal)
      << "goal on an unknown cell";
}

// Runs one query in a forked child with an iteration budget and returns "status length cost".
std::string forkedRun(const TerrainPlanningContext& ctx, PlanRequest req) {
  int fds[2];
  if (pipe(fds) != 0) return "pipe failed";
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    auto calls = std::make_shared<std::atomic<long>>(0);
    req.should_stop = [calls] { return ++*calls > 5000; };
    const PlanResult r = planPath(ctx, req);
    char buf[128];
    const int n = std::snprintf(buf, sizeof buf, "%s %.9f %.9f %zu", toString(r.status),
                                r.metrics.length_m, r.metrics.cost, r.path.size());
    if (write(fds[1], buf, static_cast<size_t>(n)) != n) _exit(2);
    _exit(0);
  }
  close(fds[1]);
  std::string out;
  char buf[128];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) out.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return out;
}

TEST_P(PlannerContract, RepeatableWithAFixedSeed) {
  PlanRequest req = request(0.6, 0.6, 3.4, 3.3, 20.0);
  const std::string a = forkedRun(*patch_, req), b = forkedRun(*patch_, req);
  ASSERT_FALSE(a.empty());
  auto si = makeSpaceInformation(*patch_);
  if (makePlanner(GetParam(), si, *patch_)->getSpecs().multithreaded) {
    // The roadmap grows in a second thread: only the outcome is reproducible.
    EXPECT_EQ(a.substr(0, a.find(' ')), b.substr(0, b.find(' ')));
  } else {
    EXPECT_EQ(a, b);
  }
  EXPECT_EQ(a.rfind("solved", 0), 0u) << a;
}

// On flat terrain (c_min per metre everywhere) the terrain objective's motion cost must be
// exactly its heuristic: AIT* (OMPL 1.5.2, asserts on) aborted when two edges of equal true
// cost differed by rounding.
TEST(TerrainCostObjective, MotionCostIsExactlyTheHeuristicOnFlatTerrain) {
  const auto ctx = makeContext(false, false);
  const auto si = makeSpaceInformation(*ctx);
  const auto objective = makeObjective(si, *ctx, ObjectiveKind::kTerrain);
  ompl::base::ScopedState<> a(si), b(si);
  int differing_traces = 0;
  for (int k = 0; k < 2000; ++k) {
    a.random();
    b.random();
    const double cost = objective->motionCost(a.get(), b.get()).value();
    EXPECT_EQ(cost, objective->motionCostHeuristic(a.get(), b.get()).value());
    const Eigen::Vector2d pa(a[0], a[1]), pb(b[0], b[1]);
    if (traceSegment(ctx->evalGrid(), pa, pb).cost != (pa - pb).norm()) ++differing_traces;
  }
  EXPECT_GT(differing_traces, 0) << "the traced integral and the length differ by rounding";
}

// OMPL's T-RRT, run with its transition test on the path-integral terrain cost, cooled until it
// rejected almost every extension on the authors' map 2 (no solution in 5 s); the registry's
// T-RRT tests transitions on the rise of the terrain cost per metre instead.
TEST(TerrainTrrt, SolvesTheAuthorsMap2) {
  const std::string dir = authorsDataDir();
  if (dir.empty())
    GTEST_SKIP() << "TERRANAV_AUTHORS_DATA is not set (the authors' maps are absent)";
  const TerrainPlanningContext ctx(loadAuthorsXmlMap(dir + "/data/map_2.xml"), TerrainSetup{});
  const std::vector<NavTask> tasks = loadAuthorsTasks(dir + "/data/tasks_map_2.xml");
  int tried = 0, solved = 0;
  for (size_t i = 0; i < tasks.size() && tried < 5; i += 17) {
    PlanRequest req;
    req.planner = "trrt";
    req.start = tasks[i].start;
    req.goal = tasks[i].goal;
    req.time_limit_s = 30.0;
    // A budget of termination checks (one per T-RRT iteration) instead of a clock.
    auto calls = std::make_shared<long>(0);
    req.should_stop = [calls] { return ++*calls > 20000; };
    const PlanResult r = planPath(ctx, req);
    if (r.status == PlanStatus::kInvalidStart || r.status == PlanStatus::kInvalidGoal) continue;
    ++tried;
    if (r.status == PlanStatus::kSolved && r.metrics.valid) ++solved;
  }
  ASSERT_EQ(tried, 5);
  EXPECT_EQ(solved, 5);
}

// A live map's unseen cells, filled for planning, cost extra per metre: a 1.6 m unseen band
// across a 4 m map is crossed when it is free to cross and skirted when crossing costs more
// than the way round it.
TEST(UnseenCells, CostExtraPerMetreSoTheKnownWayRoundWins) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 80;
  g.size_y = 80;
  MaskLayer unseen = MaskLayer::Zero(80, 80);
  for (int iy = 0; iy < 64; ++iy)  // open only along the top 0.8 m
    for (int ix = 32; ix < 48; ++ix) unseen(ix, iy) = 1;
  PlanRequest r;
  r.planner = "thetastar";
  r.start = {0.5, 1.0, 0.0};
  r.goal = {3.5, 1.0, 0.0};
  const auto plan = [&](double extra) {
    const TerrainPlanningContext ctx(ElevationMap(g, Eigen::MatrixXf::Zero(80, 80)), TerrainSetup{},
                                     unseen, extra);
    const PlanResult p = planPath(ctx, r);
    EXPECT_EQ(p.status, PlanStatus::kSolved);
    double top = 0.0;
    for (const Pose2& q : p.path) top = std::max(top, q.y);
    return top;
  };
  EXPECT_LT(plan(0.0), 1.05);  // straight across
  EXPECT_GT(plan(5.0), 3.15);  // round the band's open end
  EXPECT_THROW(TerrainPlanningContext(ElevationMap(g, Eigen::MatrixXf::Zero(80, 80)),
                                      TerrainSetup{}, unseen, -1.0),
               InputError);
  EXPECT_THROW(TerrainPlanningContext(ElevationMap(g, Eigen::MatrixXf::Zero(80, 80)),
                                      TerrainSetup{}, MaskLayer::Zero(4, 4), 1.0),
               InputError);
}

// Two surfaces continued into the unknown meet in a step nobody has seen: 0 m from the left,
// 0.3 m from the right, across a 2 m unseen band. Seen, the step blocks every way across; unseen,
// the cells whose footprint holds no known cell are free flat ground at the extra cost.
TEST(UnseenCells, AGuessedStepFarFromTheKnownCellsDoesNotBlock) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 80;
  g.size_y = 80;
  Eigen::MatrixXf z = Eigen::MatrixXf::Zero(80, 80);
  z.bottomRows(40).setConstant(0.3f);  // ix >= 40: x >= 2 m
  MaskLayer unseen = MaskLayer::Zero(80, 80);
  unseen.middleRows(20, 40).setOnes();  // x in [1, 3)
  PlanRequest r;
  r.planner = "thetastar";
  r.start = {0.5, 2.0, 0.0};
  r.goal = {3.5, 2.0, 0.0};
  const TerrainPlanningContext seen(ElevationMap(g, z), TerrainSetup{}, MaskLayer::Zero(80, 80),
                                    2.0);
  EXPECT_EQ(planPath(seen, r).status, PlanStatus::kNoPath);
  const TerrainPlanningContext guessed(ElevationMap(g, z), TerrainSetup{}, unseen, 2.0);
  EXPECT_EQ(planPath(guessed, r).status, PlanStatus::kSolved);
  const CostGrid& grid = guessed.searchGrid();
  EXPECT_EQ(grid.free(40, 40), 1);                 // on the guessed step
  EXPECT_FLOAT_EQ(grid.cost_per_m(40, 40), 3.0f);  // flat ground 1 plus the extra 2
  EXPECT_EQ(seen.searchGrid().free(40, 40), 0);
  // The same for the sampling planners' pose check and the dense re-check.
  EXPECT_TRUE(guessed.isValid({2.0, 2.0, 0.0}));
  EXPECT_FALSE(seen.isValid({2.0, 2.0, 0.0}));
  EXPECT_TRUE(guessed.evaluate({r.start, {2.0, 2.0, 0.0}, r.goal}).valid);
  // Within the footprint radius of the known cells the continued surfaces decide: flat there.
  EXPECT_EQ(grid.free(22, 40), 1);
  EXPECT_FLOAT_EQ(grid.cost_per_m(22, 40), seen.searchGrid().cost_per_m(22, 40) + 2.0f);
}

INSTANTIATE_TEST_SUITE_P(AllRegistered, PlannerContract, ::testing::ValuesIn(plannerNames()),
                         [](const ::testing::TestParamInfo<std::string>& param_info) {
                           return param_info.param;
                         });

}  // namespace
}  // namespace terranav
