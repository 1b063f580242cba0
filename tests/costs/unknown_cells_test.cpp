// costs.<term>.unknown_cells: each terrain term reads the unknown cells around a state as
// untraversable, as a collision only, or as traversable.

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "term_test_support.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {
namespace {

constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();

// 3 m x 2 m of flat ground whose cells from x = 2 m on are unknown. With Sock's Delta of three
// cells, the known cells 37-39 are undecided: untraversable only when unknown cells are.
ElevationMap halfSeenGround() {
  ElevationMap map = analyticMap(60, 40, [](double, double) { return 0.0; });
  for (int iy = 0; iy < 40; ++iy)
    for (int ix = 40; ix < 60; ++ix) map.elevation()(ix, iy) = kNaNf;
  return map;
}

TerrainSetup slopeTraversabilitySetup(UnknownCells unknown_cells) {
  TerrainSetup s;
  s.costs.method = TerrainMethod::kSlopeTraversability;
  s.costs.term("slope_traversability").unknown_cells = unknown_cells;
  return s;
}

TerrainSetup slopeSetup(UnknownCells unknown_cells) {
  TerrainSetup s;
  s.costs.method = TerrainMethod::kSlopeRoughness;
  s.costs.term("roughness").enabled = false;
  s.costs.term("slope").unknown_cells = unknown_cells;
  return s;
}

TEST(UnknownCells, SlopeTraversabilityBandCollisionOrNothingAroundUnseenGround) {
  const TerrainModel untraversable(halfSeenGround(),
                                   slopeTraversabilitySetup(UnknownCells::kUntraversable));
  const TerrainModel collision(halfSeenGround(),
                               slopeTraversabilitySetup(UnknownCells::kCollision));
  const TerrainModel traversable(halfSeenGround(),
                                 slopeTraversabilitySetup(UnknownCells::kTraversable));
  ASSERT_DOUBLE_EQ(untraversable.robot().footprint_radius_m, 0.3);
  const int y = 20;
  // 0.35 m from the first undecided cell: inside the 0.75 m band, outside the footprint.
  EXPECT_GT(valueAt(untraversable, "slope_traversability", 30, y), 0.1f);
  EXPECT_FALSE(collisionAt(untraversable, 30, y));
  EXPECT_EQ(valueAt(collision, "slope_traversability", 30, y), 0.0f);
  EXPECT_FALSE(collisionAt(collision, 30, y));
  EXPECT_EQ(valueAt(traversable, "slope_traversability", 30, y), 0.0f);
  EXPECT_FALSE(collisionAt(traversable, 30, y));
  // 0.2 m from it: the footprint reaches undecided ground.
  EXPECT_TRUE(collisionAt(untraversable, 33, y));
  EXPECT_TRUE(collisionAt(collision, 33, y));
  EXPECT_EQ(valueAt(collision, "slope_traversability", 33, y), 0.0f);
  EXPECT_FALSE(collisionAt(traversable, 33, y));
  // A state on an unknown cell is a collision whatever the term reads.
  for (const TerrainModel* m : {&untraversable, &collision, &traversable})
    EXPECT_TRUE(collisionAt(*m, 45, y));
  // The clearance an escape compares is the one the term tests: to the undecided cells when
  // unknown cells count (the stricter of both readings for `collision`), none for `traversable`.
  const Eigen::Vector2d c30 = centreOf(untraversable, 30, y);
  const float strict = untraversable.costModel().clearanceAt(c30.x(), c30.y());
  EXPECT_NEAR(strict, 0.35f, 0.051f);
  EXPECT_EQ(collision.costModel().clearanceAt(c30.x(), c30.y()), strict);
  EXPECT_TRUE(std::isinf(traversable.costModel().clearanceAt(c30.x(), c30.y())));
  EXPECT_EQ(traversable.costModel().clearanceAt(-1.0, -1.0), 0.0f);  // off the map
  // The layers known-only reading uses exist only where a term reads them.
  EXPECT_TRUE(untraversable.layers().known_only.empty());
  EXPECT_FALSE(collision.layers().known_only.empty());
  for (const TerrainModel* m : {&untraversable, &collision, &traversable})
    expectReferenceAgreesAtCellCentres(*m, 1e-5f);
}

TEST(UnknownCells, PlaneFitOverTheKnownCellsOnlyWhenTheTermSaysTraversable) {
  const TerrainModel untraversable(halfSeenGround(), slopeSetup(UnknownCells::kUntraversable));
  const TerrainModel traversable(halfSeenGround(), slopeSetup(UnknownCells::kTraversable));
  const int y = 20;
  // The 0.3 m disk of cell 36 reaches the unknown cells from 40 on.
  EXPECT_TRUE(collisionAt(untraversable, 36, y));
  EXPECT_FALSE(collisionAt(traversable, 36, y));
  EXPECT_NEAR(valueAt(traversable, "slope", 36, y), 0.0f, 1e-6);
  EXPECT_FALSE(collisionAt(untraversable, 30, y));
  expectReferenceAgreesAtCellCentres(traversable, 1e-5f);
}

TEST(UnknownCells, AnalysisThatCountsUnknownAsTraversableLeavesNothingToChoose) {
  TerrainSetup s = slopeTraversabilitySetup(UnknownCells::kUntraversable);
  s.analysis.unknown_is_traversable = true;
  const TerrainModel lenient(halfSeenGround(), s);
  const TerrainModel traversable(halfSeenGround(),
                                 slopeTraversabilitySetup(UnknownCells::kTraversable));
  EXPECT_FALSE(collisionAt(lenient, 33, 20));
  for (int ix = 0; ix < 40; ++ix)
    EXPECT_EQ(valueAt(lenient, "slope_traversability", ix, 20),
              valueAt(traversable, "slope_traversability", ix, 20))
        << ix;
}

TEST(UnknownCells, TheSettingRoundTripsThroughYamlAndBadValuesNameTheKey) {
  const CostParams p = readCostParams(ConfigNode::parse(
      "slope_traversability: {unknown_cells: collision}\nslope: {unknown_cells: traversable}\n",
      "unknown.yaml"));
  EXPECT_EQ(p.term("slope_traversability").unknown_cells, UnknownCells::kCollision);
  EXPECT_EQ(p.term("slope").unknown_cells, UnknownCells::kTraversable);
  EXPECT_EQ(p.term("roughness").unknown_cells, UnknownCells::kUntraversable);
  std::ostringstream yaml;
  writeCostParams(p, yaml, "");
  EXPECT_NE(yaml.str().find("inflation_radius: 0.75, unknown_cells: collision}"), std::string::npos)
      << yaml.str();
  // The default is not written, so files of configurations without the key keep their text.
  EXPECT_EQ(yaml.str().find("roughness: {enabled: true, cost_weight: 1000, cost_power: 1, unknown"),
            std::string::npos)
      << yaml.str();
  const CostParams back = readCostParams(ConfigNode::parse(yaml.str(), "written.yaml"));
  for (const TermSettings& t : p.terms)
    EXPECT_EQ(back.term(t.spec->name).unknown_cells, t.unknown_cells) << t.spec->name;
  try {
    readCostParams(ConfigNode::parse("slope: {unknown_cells: sometimes}\n", "bad.yaml"));
    FAIL() << "accepted unknown_cells: sometimes";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown_cells"), std::string::npos) << m;
    EXPECT_NE(m.find("sometimes"), std::string::npos) << m;
  }
  // A term that reads no map cells refuses the setting.
  TerrainSetup s = slopeTraversabilitySetup(UnknownCells::kUntraversable);
  s.costs.term("goal").unknown_cells = UnknownCells::kTraversable;
  try {
    const TerrainModel model(halfSeenGround(), s);
    FAIL() << "the goal term accepted unknown_cells";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown_cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace terranav
