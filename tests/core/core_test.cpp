#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/core/grid_geometry.hpp"
#include "terranav/core/pose.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {
namespace {

TEST(GridGeometry, CellCentreAndLookupAreInverse) {
  GridGeometry g;
  g.origin = {-1.0, 2.0};
  g.resolution = 0.1;
  g.size_x = 30;
  g.size_y = 10;
  const CellIndex c{7, 3};
  const Eigen::Vector2d p = g.cellCenter(c);
  EXPECT_NEAR(p.x(), -1.0 + 0.75, 1e-12);
  EXPECT_NEAR(p.y(), 2.0 + 0.35, 1e-12);
  EXPECT_EQ(*g.cellAt(p), c);
  EXPECT_FALSE(g.cellAt({-1.01, 2.5}).has_value());
  EXPECT_FALSE(g.cellAt({2.0, 2.5}).has_value());  // max edge excluded
}

TEST(GridGeometry, RejectsNegativeResolution) {
  GridGeometry g;
  g.resolution = -0.05;
  g.size_x = g.size_y = 4;
  EXPECT_THROW(g.validate("map.yaml"), InputError);
  try {
    g.validate("map.yaml");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("map.yaml: resolution"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("-0.05"), std::string::npos) << e.what();
  }
}

TEST(Pose, WrapAngleAndPathLength) {
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.5), -0.5, 1e-12);
  EXPECT_NEAR(pathLength({{0, 0, 0}, {3, 4, 0}, {3, 5, 0}}), 6.0, 1e-12);
  EXPECT_NEAR(yawFromQuaternion(std::sin(0.3), std::cos(0.3)), 0.6, 1e-12);
}

TEST(RandomEngine, SameSeedSameStreamAndNormalMoments) {
  RandomEngine a(42), b(42), c(43);
  EXPECT_EQ(a(), b());
  EXPECT_NE(a(), c());
  RandomEngine rng(7);
  Eigen::ArrayXf draws(200001);
  rng.fillNormal(draws);
  EXPECT_TRUE(draws.allFinite());
  EXPECT_NEAR(draws.mean(), 0.0, 0.01);
  EXPECT_NEAR(std::sqrt((draws - draws.mean()).square().mean()), 1.0, 0.01);
  EXPECT_NE(deriveSeed(1, 0), deriveSeed(1, 1));
}

TEST(TextIo, ParseNumberTakesInfinityAndNanOnlyWhenAsked) {
  double v = 0.0;
  EXPECT_FALSE(io::parseNumber("inf", v));
  EXPECT_FALSE(io::parseNumber("nan", v));
  EXPECT_TRUE(io::parseNumber("nan", v, true));
  EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(io::parseNumber("inf", v, true));
  EXPECT_TRUE(io::parseNumber("inf", v, false, true));
  EXPECT_EQ(v, INFINITY);
  EXPECT_TRUE(io::parseNumber("-inf", v, false, true));
  EXPECT_EQ(v, -INFINITY);
  EXPECT_TRUE(io::parseNumber("+2.5", v));
  EXPECT_EQ(v, 2.5);
  EXPECT_FALSE(io::parseNumber("2.5 ", v));
}

TEST(ConfigNode, UnknownKeyListsValidKeys) {
  const auto node = ConfigNode::parse("alpha: 1\nbetta: 2\n", "params.yaml");
  try {
    node.allowOnly({"alpha", "beta"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("params.yaml: betta: unknown key"), std::string::npos) << msg;
    EXPECT_NE(msg.find("alpha, beta"), std::string::npos) << msg;
  }
}

TEST(ConfigNode, NonNumericAndNanValuesAreErrors) {
  const auto node = ConfigNode::parse("terrain:\n  height: abc\n  width: .nan\n", "s.yaml");
  const auto terrain = node.child("terrain");
  EXPECT_THROW(terrain.require<double>("height"), InputError);
  EXPECT_THROW(terrain.require<double>("width"), InputError);
  try {
    terrain.require<double>("height");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml: terrain.height: expected a number (got 'abc')"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(node.child("missing"), InputError);
  EXPECT_THROW(ConfigNode::parse("a: [1, 2", "bad.yaml"), InputError);
}

}  // namespace
}  // namespace terranav
