// The step term: the largest step between neighbouring known cells in the footprint. A 5 cm pit
// in flat ground gives 0.05 where the footprint covers the pit wall and 0 away from it, a tilted
// plane the diagonal per-cell rise; precomputed and literal evaluation agree; critical_m turns
// steps into collisions; the layer is computed exactly when the term needs it.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "term_test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/costs/trajectory_cost.hpp"

namespace terranav {
namespace {

constexpr float kDepth = 0.05f;

// 3 x 3 m of flat ground with a 1.25 m square pit, cells [20, 45) x [20, 45), 5 cm deep. The
// footprint radius is 0.3 m = 6 cells.
ElevationMap pitMap() {
  ElevationMap map = analyticMap(60, 60, [](double, double) { return 0.0; });
  for (int iy = 20; iy < 45; ++iy)
    for (int ix = 20; ix < 45; ++ix) map.at(ix, iy) = -kDepth;
  return map;
}

TerrainSetup stepSetup(double critical_m = 0.0) {
  return singleTermSetup("step", [&](TerrainSetup& s) {
    s.costs.term("step").values[0] = critical_m;  // critical_m
  });
}

TEST(StepTerm, APitGivesItsDepthWhereTheFootprintCoversTheWall) {
  const TerrainModel model(pitMap(), stepSetup());
  ASSERT_TRUE(model.setup().analysis.neighbour_step_layer);
  // Along row iy = 32 (the pit's middle): the wall lies between ix = 19 and 20 and between
  // ix = 44 and 45; a footprint 6 cells around ix holds both sides of one when
  // 14 <= ix <= 25 or 39 <= ix <= 50.
  for (int ix = 0; ix < 60; ++ix) {
    const bool covers_wall = (ix >= 14 && ix <= 25) || (ix >= 39 && ix <= 50);
    EXPECT_EQ(valueAt(model, "step", ix, 32), covers_wall ? kDepth : 0.0f) << ix;
    // critical_m 0: a cost only; a collision only where the footprint leaves the map.
    EXPECT_EQ(collisionAt(model, ix, 32), ix < 6 || ix >= 54) << ix;
  }
  // The pit floor away from the walls and the ground far from it are flat.
  EXPECT_EQ(valueAt(model, "step", 32, 32), 0.0f);
  EXPECT_EQ(valueAt(model, "step", 5, 5), 0.0f);
  // Its cost: weight x step.
  const Eigen::Vector2d wall = centreOf(model, 22, 32);
  EXPECT_NEAR(model.costModel().stateCost(wall.x(), wall.y()).cost, 500.0 * kDepth, 1e-4);
}

TEST(StepTerm, ATiltedPlaneGivesTheDiagonalPerCellRise) {
  // z = a x + b y: neighbouring cells differ by res |a|, res |b| or res |a +- b|.
  const double a = 0.12, b = 0.07;
  const TerrainModel model(analyticMap(40, 40, [&](double x, double y) { return a * x + b * y; }),
                           stepSetup());
  for (int iy = 0; iy < 40; iy += 3)
    for (int ix = 0; ix < 40; ix += 3)
      EXPECT_NEAR(valueAt(model, "step", ix, iy), 0.05 * (a + b), 1e-6) << ix << "," << iy;
}

TEST(StepTerm, PrecomputedAndReferenceEvaluationAgree) {
  RandomEngine rng(5);
  ElevationMap map = analyticMap(30, 25, [&](double x, double y) {
    return 0.2 * std::sin(2.0 * x) * std::cos(y) + 0.04 * rng.uniform();
  });
  map.at(12, 7) = map.at(3, 20) = std::numeric_limits<float>::quiet_NaN();
  expectReferenceAgreesAtCellCentres(TerrainModel(map, stepSetup(0.05)));
}

TEST(StepTerm, CriticalStepMakesACollision) {
  const ElevationMap map = pitMap();
  const TerrainModel below(map, stepSetup(0.04));
  EXPECT_TRUE(collisionAt(below, 22, 32));   // 0.05 > 0.04
  EXPECT_FALSE(collisionAt(below, 8, 8));    // flat
  EXPECT_FALSE(collisionAt(below, 32, 32));  // the pit floor
  const TerrainModel above(map, stepSetup(0.06));
  EXPECT_FALSE(collisionAt(above, 22, 32));
  // A trajectory across the wall is a collision under the lower critical value only.
  std::vector<Pose2> states;
  std::vector<Twist> controls;
  for (int ix = 8; ix <= 30; ++ix) {
    const Eigen::Vector2d c = centreOf(below, ix, 32);
    states.push_back({c.x(), c.y(), 0.0});
    controls.push_back({0.5, 0.0});
  }
  const Path reference{states.front(), states.back()};
  const CostContext context{&reference, states.back(), 0.1, 0.0, {}};
  const TrajectoryCostBreakdown hit =
      TrajectoryCost(below.costModel()).evaluate(states, controls, context);
  const TrajectoryCostBreakdown cost =
      TrajectoryCost(above.costModel()).evaluate(states, controls, context);
  EXPECT_TRUE(hit.collision);
  EXPECT_FALSE(cost.collision);
  EXPECT_NEAR(cost.term("step"), 500.0 * kDepth, 1e-4);  // max aggregation: the largest step
}

TEST(StepTerm, TheLayerIsComputedExactlyWhenTheTermIsActive) {
  TerrainSetup off = stepSetup();
  off.costs.term("step").enabled = false;
  const TerrainModel without(pitMap(), off);
  EXPECT_FALSE(without.setup().analysis.neighbour_step_layer);
  EXPECT_EQ(without.layers().max_neighbour_step_m.size(), 0);
  // A cost model over layers analysed without it refuses the term, naming the layer.
  const ElevationMap map = pitMap();
  const TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
  try {
    TerrainCostModel(map, layers, stepSetup().resolved().costs);
    FAIL() << "a missing layer was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_neighbour_step_m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terranav
