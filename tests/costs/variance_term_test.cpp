// The variance term: the largest height standard deviation of the map's known cells in the
// footprint. It reads the map's variance layer (0 on ground truth), its critical value makes
// collisions, precomputed and literal evaluation agree, and unknown cells stay collisions.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "term_test_support.hpp"
#include "terranav/core/random.hpp"

namespace terranav {
namespace {

TerrainSetup varianceSetup(double critical_m = 0.0) {
  return singleTermSetup("variance", [&](TerrainSetup& s) {
    s.costs.term("variance").values[0] = critical_m;  // critical_m
  });
}

// Flat 2 x 2 m ground, exact (variance 0) but for one cell measured with a 3 cm deviation.
ElevationMap oneUncertainCell() {
  ElevationMap map = analyticMap(40, 40, [](double, double) { return 0.1; });
  map.variance()(20, 20) = 0.03f * 0.03f;
  return map;
}

TEST(VarianceTerm, ReadsTheLargestDeviationInTheFootprint) {
  const TerrainModel model(oneUncertainCell(), varianceSetup());
  ASSERT_TRUE(model.setup().analysis.height_std_layer);
  for (int ix = 0; ix < 40; ++ix) {
    // The footprint (6 cells) around (ix, 20) holds the cell when |ix - 20| <= 6.
    const float expected = std::abs(ix - 20) <= 6 ? std::sqrt(0.03f * 0.03f) : 0.0f;
    EXPECT_EQ(valueAt(model, "variance", ix, 20), expected) << ix;
    EXPECT_EQ(collisionAt(model, ix, 20), ix < 6 || ix >= 34) << ix;  // footprint off the map
  }
  const Eigen::Vector2d c = centreOf(model, 22, 20);
  EXPECT_NEAR(model.costModel().stateCost(c.x(), c.y()).cost, 1000.0 * 0.03, 1e-3);
  // Ground truth: no deviation anywhere.
  const TerrainModel exact(analyticMap(40, 40, [](double, double) { return 0.1; }),
                           varianceSetup());
  EXPECT_EQ(valueAt(exact, "variance", 20, 20), 0.0f);
}

TEST(VarianceTerm, CriticalDeviationMakesACollisionAndUnknownCellsStayCollisions) {
  ElevationMap map = oneUncertainCell();
  map.at(10, 10) = std::numeric_limits<float>::quiet_NaN();
  const TerrainModel model(map, varianceSetup(0.02));
  EXPECT_TRUE(collisionAt(model, 24, 20));   // 0.03 > 0.02
  EXPECT_FALSE(collisionAt(model, 30, 20));  // out of the footprint's reach
  EXPECT_TRUE(collisionAt(model, 10, 10));   // unknown cell
  EXPECT_FALSE(collisionAt(model, 11, 10));  // next to it: the known cells' deviation, 0
  const TerrainModel looser(map, varianceSetup(0.04));
  EXPECT_FALSE(collisionAt(looser, 24, 20));
}

TEST(VarianceTerm, PrecomputedAndReferenceEvaluationAgree) {
  RandomEngine rng(9);
  ElevationMap map = analyticMap(30, 25, [](double x, double y) { return 0.1 * x - 0.2 * y; });
  for (long i = 0; i < map.variance().size(); ++i)
    map.variance().data()[i] = static_cast<float>(1e-4 * rng.uniform());
  map.at(10, 10) = std::numeric_limits<float>::quiet_NaN();
  expectReferenceAgreesAtCellCentres(TerrainModel(map, varianceSetup(0.009)));
}

}  // namespace
}  // namespace terranav
