// Cost terms: per-state and batch evaluation agree, aggregation modes, collisions, planner
// segment costs, the reference evaluation mode, strict parameter reading and the YAML round
// trip of the footprint terms' keys.

#include <cmath>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"

namespace terranav {
namespace {

/// 2 x 2 m flat map (40 x 40 cells of 0.05 m) with hand-made layers: slope grows linearly with
/// x (0 .. 0.39 rad), roughness is 0.001 m, and column ix = 30 is untraversable.
struct Fixture {
  ElevationMap map;
  TerrainLayers layers;
  Fixture() {
    GridGeometry g;
    g.resolution = 0.05;
    g.size_x = 40;
    g.size_y = 40;
    map = ElevationMap(g, Eigen::MatrixXf::Zero(40, 40));
    layers.geometry = g;
    layers.slope_rad.resize(40, 40);
    for (int ix = 0; ix < 40; ++ix) layers.slope_rad.row(ix).setConstant(0.01f * ix);
    layers.roughness_m = Eigen::MatrixXf::Constant(40, 40, 0.001f);
    layers.traversable = MaskLayer::Ones(40, 40);
    layers.traversable.row(30).setZero();
    layers.distance_to_untraversable_m.resize(40, 40);
    for (int ix = 0; ix < 40; ++ix)
      layers.distance_to_untraversable_m.row(ix).setConstant(0.05f * std::abs(ix - 30));
  }
};

CostParams srParams(Aggregation aggregation) {
  CostParams p;
  p.method = TerrainMethod::kSlopeRoughness;
  p.aggregation = aggregation;
  return p;
}

CostParams stParams(Aggregation aggregation) {
  CostParams p = srParams(aggregation);
  p.method = TerrainMethod::kSlopeTraversability;
  return p;
}

/// A batch of random rollouts around the map centre.
RolloutBatch randomBatch(int samples, int steps, std::uint64_t seed) {
  RolloutBatch b;
  b.resize(samples, steps);
  RandomEngine rng(seed);
  for (int k = 0; k < samples; ++k) {
    double x = 0.3 + 0.5 * rng.uniform(), y = 0.3 + 1.4 * rng.uniform(), yaw = 6.28 * rng.uniform();
    for (int t = 0; t < steps; ++t) {
      b.v(k, t) = static_cast<float>(rng.uniform() - 0.3);
      b.w(k, t) = static_cast<float>(2.0 * rng.uniform() - 1.0);
      yaw += b.w(k, t) * 0.1;
      x += b.v(k, t) * std::cos(yaw) * 0.1;
      y += b.v(k, t) * std::sin(yaw) * 0.1;
      b.x(k, t) = static_cast<float>(x);
      b.y(k, t) = static_cast<float>(y);
      b.yaw(k, t) = static_cast<float>(yaw);
    }
  }
  return b;
}

TEST(CostTerms, BatchAndPerTrajectoryEvaluationAgree) {
  const Fixture f;
  const Path reference{{0.2, 0.2, 0.0}, {1.0, 1.2, 0.0}, {1.8, 1.0, 0.0}};
  CostContext context;
  context.reference = &reference;
  context.goal = {1.5, 1.0, 0.5};
  for (const CostParams& params : {srParams(Aggregation::kSum), srParams(Aggregation::kMax),
                                   stParams(Aggregation::kSum), stParams(Aggregation::kMax)}) {
    CostParams p = params;
    p.term("control_effort").enabled = true;
    const TerrainCostModel model(f.map, f.layers, p);
    const TrajectoryCost cost(model);
    const RolloutBatch batch = randomBatch(64, 30, 7);
    CostScratch scratch = cost.makeScratch(64);
    Eigen::ArrayXf total;
    cost.evaluate(batch, context, scratch, total);
    int collisions = 0;
    for (int k = 0; k < 64; ++k) {
      std::vector<Pose2> states;
      std::vector<Twist> controls;
      for (int t = 0; t < 30; ++t) {
        states.push_back({batch.x(k, t), batch.y(k, t), batch.yaw(k, t)});
        controls.push_back({batch.v(k, t), batch.w(k, t)});
      }
      const TrajectoryCostBreakdown b = cost.evaluate(states, controls, context);
      EXPECT_NEAR(total[k], b.total, 1e-3 * std::max(1.0, std::abs(b.total))) << k;
      EXPECT_EQ(scratch.collision[k] > 0.0f, b.collision) << k;
      collisions += b.collision ? 1 : 0;
    }
    // The fixture makes both outcomes occur, so the flags are really compared.
    EXPECT_GT(collisions, 0);
    EXPECT_LT(collisions, 64);
  }
}

TEST(CostTerms, SumAndMaxAggregationOfSlope) {
  const Fixture f;
  // A straight run along x over cells ix = 8..12: slopes 0.08 .. 0.12 rad.
  std::vector<Pose2> states;
  std::vector<Twist> controls;
  for (int ix = 8; ix <= 12; ++ix) {
    states.push_back({(ix + 0.5) * 0.05, 1.0, 0.0});
    controls.push_back({0.5, 0.0});
  }
  const Path reference{{0.0, 1.0, 0.0}, {2.0, 1.0, 0.0}};
  CostContext context{&reference, {0.625, 1.0, 0.0}, 0.1, 0.0, {}};
  for (Aggregation a : {Aggregation::kSum, Aggregation::kMax}) {
    CostParams p = srParams(a);
    p.term("slope").power = 2.0;
    const TerrainCostModel model(f.map, f.layers, p);
    const TrajectoryCostBreakdown b = TrajectoryCost(model).evaluate(states, controls, context);
    const double s = a == Aggregation::kSum ? 0.08 + 0.09 + 0.10 + 0.11 + 0.12 : 0.12;
    EXPECT_NEAR(b.term("slope"), 10.0 * s * s, 1e-5);  // alpha S^beta with S summed or maximised
    EXPECT_NEAR(b.term("roughness"), 1000.0 * (a == Aggregation::kSum ? 0.005 : 0.001), 1e-4);
    EXPECT_NEAR(b.term("reference"), 0.0, 1e-6);
    EXPECT_NEAR(b.term("goal"), 0.0, 1e-5);
    EXPECT_FALSE(b.collision);
  }
}

TEST(CostTerms, CriticalValuesAndClearanceMakeCollisions) {
  Fixture f;
  const TerrainCostModel sr(f.map, f.layers, srParams(Aggregation::kMax));
  EXPECT_FALSE(sr.stateAt(20 * 0.05 + 0.01, 1.0).collision);  // slope 0.20 is not over 0.2
  EXPECT_TRUE(sr.stateAt(21 * 0.05 + 0.01, 1.0).collision);   // 0.21 is
  EXPECT_TRUE(sr.stateAt(-0.1, 1.0).collision);               // off the map
  // With the clearance requirement SR also refuses footprints over untraversable cells.
  CostParams guarded = srParams(Aggregation::kMax);
  guarded.require_clearance = true;
  f.layers.slope_rad.setZero();  // only the clearance can make a collision now
  const TerrainCostModel flat_guarded(f.map, f.layers, guarded);
  const TerrainCostModel flat_sr(f.map, f.layers, srParams(Aggregation::kMax));
  EXPECT_TRUE(flat_guarded.stateAt(28 * 0.05 + 0.01, 1.0).collision);  // clearance 0.10 m
  EXPECT_FALSE(flat_sr.stateAt(28 * 0.05 + 0.01, 1.0).collision);
  EXPECT_FALSE(flat_guarded.stateAt(20 * 0.05 + 0.01, 1.0).collision);  // clearance 0.50 m
  const TerrainCostModel st(f.map, f.layers, stParams(Aggregation::kMax));
  // Clearance |ix - 30| * 0.05 against the footprint radius 0.3 (inflation radius 0.75).
  EXPECT_TRUE(st.stateAt(25 * 0.05 + 0.01, 1.0).collision);   // 0.25 m
  EXPECT_FALSE(st.stateAt(24 * 0.05 + 0.01, 1.0).collision);  // 0.30 m
  EXPECT_FLOAT_EQ(st.termValue("slope_traversability", 24 * 0.05 + 0.01, 1.0), 1.0f);
  EXPECT_FLOAT_EQ(st.termValue("slope_traversability", 15 * 0.05 + 0.01, 1.0), 0.0f);  // 0.75 m
  const float d = 0.5f;                                                                // ix = 20
  EXPECT_NEAR(st.termValue("slope_traversability", 20 * 0.05 + 0.01, 1.0),
              (0.3f / d - 0.3f / 0.75f) / (1.0f - 0.3f / 0.75f), 1e-6);
  EXPECT_NEAR(st.stateCost(20 * 0.05 + 0.01, 1.0).cost,
              20.0 * (0.3 / d - 0.3 / 0.75) / (1.0 - 0.3 / 0.75), 1e-4);
}

TEST(CostTerms, SegmentCostForPlanners) {
  Fixture f;
  f.layers.slope_rad.setZero();
  f.layers.roughness_m.setZero();
  const TerrainCostModel sr(f.map, f.layers, srParams(Aggregation::kSum));
  // Zero terrain cost: the cost is the length (minCostPerMetre = 1 is tight).
  EXPECT_NEAR(sr.segmentCost({0.4, 0.4}, {1.6, 0.9}), 1.3, 1e-9);
  f.layers.slope_rad.setConstant(0.1f);
  const TerrainCostModel tilted(f.map, f.layers, srParams(Aggregation::kSum));
  EXPECT_NEAR(tilted.segmentCost({0.4, 0.4}, {1.6, 0.9}), 1.3 * (1.0 + 10.0 * 0.1), 1e-5);
  // Across the untraversable column under ST: infinite.
  const TerrainCostModel st(f.map, f.layers, stParams(Aggregation::kSum));
  EXPECT_TRUE(std::isinf(st.segmentCost({0.5, 1.0}, {1.9, 1.0})));
  EXPECT_TRUE(std::isinf(sr.segmentCost({0.5, 1.0}, {2.5, 1.0})));  // leaves the map
  // The footprint (0.3 m) may not hang over the map's edge.
  EXPECT_TRUE(std::isinf(sr.segmentCost({1.0, 1.0}, {1.0, 1.8})));
  EXPECT_FALSE(std::isinf(sr.segmentCost({1.0, 1.0}, {1.0, 1.65})));
}

TEST(CostTerms, ReferenceModeAgreesWithPrecomputedLayers) {
  // A tilted plane z = 0.1 x + 0.05 y: slope atan(|(0.1, 0.05)|), roughness 0.
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 60;
  g.size_y = 60;
  Eigen::MatrixXf z(60, 60);
  for (int ix = 0; ix < 60; ++ix)
    for (int iy = 0; iy < 60; ++iy)
      z(ix, iy) = static_cast<float>(0.1 * (ix + 0.5) * 0.05 + 0.05 * (iy + 0.5) * 0.05);
  const ElevationMap plane(g, z);
  const TerrainLayers layers = analyzeTerrain(plane, TerrainAnalysisParams{});
  const double expected = std::atan(std::hypot(0.1, 0.05));
  for (TerrainMethod method :
       {TerrainMethod::kSlopeRoughness, TerrainMethod::kSlopeTraversability}) {
    CostParams p = srParams(Aggregation::kSum);
    p.method = method;
    const TerrainCostModel model(plane, layers, p);
    for (double x : {0.8, 1.05, 1.52}) {
      for (double y : {0.9, 1.43}) {
        const TerrainState a = model.stateAt(x, y, TerrainEvaluation::kPrecomputed);
        const TerrainState b = model.stateAt(x, y, TerrainEvaluation::kReference);
        if (method == TerrainMethod::kSlopeRoughness) {
          // Stated tolerance: 1e-3 rad of slope, 1e-4 m of roughness (float layers, nearest
          // cell centre versus exact position on a plane).
          EXPECT_NEAR(a.inputs.slope_rad, expected, 1e-3);
          EXPECT_NEAR(b.inputs.slope_rad, expected, 1e-3);
          EXPECT_NEAR(a.inputs.roughness_m, b.inputs.roughness_m, 1e-4);
        }
        EXPECT_EQ(a.collision, b.collision);
      }
    }
  }
}

TEST(CostTerms, InvalidParametersAreRejectedWithTheKey) {
  const auto read = [](const std::string& text) {
    return readCostParams(ConfigNode::parse(text, "test.yaml"));
  };
  EXPECT_NO_THROW(read("aggregation: sum\nslope: {cost_weight: 3}\n"));
  EXPECT_EQ(read("aggregation: sum\n").aggregation, Aggregation::kSum);
  try {
    read("goal: {cost_weight: -1}\n");
    FAIL() << "negative weight accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal.cost_weight"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read("aggregation: mean\n"), InputError);
  EXPECT_THROW(read("goal_angle: {threshold: .nan}\n"), InputError);
  EXPECT_THROW(read("slope_crit: 0.2\n"), InputError);  // a robot value, not a cost key
  try {
    read("sloep: {cost_weight: 1}\n");
    FAIL() << "unknown key accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sloep"), std::string::npos) << e.what();
  }
  // The inflation radius must lie beyond the robot's footprint radius (0.3 m).
  CostParams p;
  p.method = TerrainMethod::kSlopeTraversability;
  p.term("slope_traversability").values[0] = 0.2;
  const Fixture f;
  EXPECT_THROW(TerrainCostModel(f.map, f.layers, p), InputError);
}

TEST(CostTerms, FootprintTermKeysRoundTripThroughYaml) {
  const CostParams p = readCostParams(
      ConfigNode::parse("step: {enabled: true, cost_weight: 200, critical_m: 0.03}\n"
                        "stability: {enabled: true, cost_power: 2, min_margin_rad: 0.1}\n"
                        "variance: {cost_weight: 50, critical_m: 0.05}\n",
                        "footprint.yaml"));
  EXPECT_TRUE(p.term("step").enabled);
  EXPECT_DOUBLE_EQ(p.term("step").param("critical_m"), 0.03);
  EXPECT_DOUBLE_EQ(p.term("stability").power, 2.0);
  EXPECT_DOUBLE_EQ(p.term("stability").param("min_margin_rad"), 0.1);
  EXPECT_FALSE(p.term("variance").enabled);  // the default
  EXPECT_DOUBLE_EQ(p.term("variance").param("critical_m"), 0.05);
  std::ostringstream yaml;
  writeCostParams(p, yaml, "");
  for (const char* line :
       {"step: {enabled: true, cost_weight: 200, cost_power: 1, critical_m: 0.03}",
        "stability: {enabled: true, cost_weight: 10, cost_power: 2, min_margin_rad: 0.1}",
        "variance: {enabled: false, cost_weight: 50, cost_power: 1, critical_m: 0.05}"})
    EXPECT_NE(yaml.str().find(line), std::string::npos) << line << " not in\n" << yaml.str();
  const CostParams back = readCostParams(ConfigNode::parse(yaml.str(), "written.yaml"));
  for (const char* name : {"step", "stability", "variance"}) {
    EXPECT_EQ(back.term(name).enabled, p.term(name).enabled) << name;
    EXPECT_EQ(back.term(name).weight, p.term(name).weight) << name;
    EXPECT_EQ(back.term(name).power, p.term(name).power) << name;
    EXPECT_EQ(back.term(name).values, p.term(name).values) << name;
  }
  // A negative critical value is refused with the file, the key and the value.
  for (const char* text : {"step: {critical_m: -0.01}\n", "variance: {critical_m: -0.01}\n",
                           "stability: {min_margin_rad: -0.01}\n"}) {
    try {
      readCostParams(ConfigNode::parse(text, "bad.yaml"));
      FAIL() << "accepted " << text;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("bad.yaml"), std::string::npos) << m;
      EXPECT_NE(m.find("-0.01"), std::string::npos) << m;
      EXPECT_TRUE(m.find("critical_m") != std::string::npos ||
                  m.find("min_margin_rad") != std::string::npos)
          << m;
    }
  }
}

}  // namespace
}  // namespace terranav
