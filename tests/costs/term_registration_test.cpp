// A cost term added through the registration line alone: it appears in the YAML reader and
// writer, in the batch evaluation and in the per-trajectory evaluation, with the same values.

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/cost_term.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"

namespace terranav {
namespace {

/// Test-only general term: mean forward speed, S = mean(max(v, 0)) * scale.
class SpeedTerm final : public CostTermModel {
 public:
  explicit SpeedTerm(double scale) : scale_(static_cast<float>(scale)) {}
  void accumulate(const StepView& s, float* acc) const override {
    for (int k = 0; k < s.samples; ++k) acc[k] += std::max(0.0f, s.v[k]) * scale_;
  }
  double finish(float acc, const TrajectoryEnd& end) const override { return acc / end.steps; }

 private:
  float scale_;
};

TermRegistration speedTerm() {
  return {"speed",
          nullptr,
          {false, 1.0, 1.0},
          {{"scale", 1.0, ParamRange::kPositive, "multiplies the speed"}},
          [](const TermSettings& s, const TermContext&) -> std::unique_ptr<CostTermModel> {
            return std::make_unique<SpeedTerm>(s.param("scale"));
          },
          "mean forward speed (test only)"};
}

TEST(TermRegistration, ARegisteredTermWorksEndToEnd) {
  CostTermRegistry registry = CostTermRegistry::builtin();
  registry.add(speedTerm());
  EXPECT_THROW(registry.add(speedTerm()), InputError);  // one name, one term

  // The YAML reader knows the new key and its parameter; the writer writes them back.
  const CostParams defaults(registry);
  const CostParams p = readCostParams(
      ConfigNode::parse("method: none\nspeed: {enabled: true, cost_weight: 3, scale: 2}\n",
                        "speed.yaml"),
      defaults);
  EXPECT_TRUE(p.term("speed").enabled);
  EXPECT_DOUBLE_EQ(p.term("speed").param("scale"), 2.0);
  std::ostringstream yaml;
  writeCostParams(p, yaml, "");
  EXPECT_NE(yaml.str().find("speed: {enabled: true, cost_weight: 3, cost_power: 1, scale: 2}"),
            std::string::npos)
      << yaml.str();
  EXPECT_THROW(readCostParams(ConfigNode::parse("speed: {scale: -1}\n", "s.yaml"), defaults),
               InputError);
  EXPECT_THROW(readCostParams(ConfigNode::parse("speed: {scael: 1}\n", "s.yaml"), defaults),
               InputError);

  GridGeometry g;
  g.resolution = 0.1;
  g.size_x = g.size_y = 40;
  const ElevationMap map(g, Eigen::MatrixXf::Zero(40, 40));
  const TerrainLayers layers = analyzeTerrain(map, TerrainAnalysisParams{});
  const TerrainCostModel model(map, layers, p);
  ASSERT_GE(model.termIndex("speed"), 0);
  const TrajectoryCost cost(model);

  // Constant speeds 0.1, 0.2, ... per sample; the other active terms are the built-in ones.
  const Path reference{{0.5, 2.0, 0.0}, {3.5, 2.0, 0.0}};
  const CostContext context{&reference, {3.0, 2.0, 0.0}, 0.1, 0.0, {}};
  RolloutBatch batch;
  batch.resize(4, 10);
  for (int k = 0; k < 4; ++k)
    for (int t = 0; t < 10; ++t) {
      batch.v(k, t) = 0.1f * (k + 1);
      batch.w(k, t) = 0.0f;
      batch.x(k, t) = 1.0f + batch.v(k, t) * 0.1f * (t + 1);
      batch.y(k, t) = 2.0f;
      batch.yaw(k, t) = 0.0f;
    }
  CostScratch scratch = cost.makeScratch(4);
  Eigen::ArrayXf total;
  cost.evaluate(batch, context, scratch, total);
  for (int k = 0; k < 4; ++k) {
    std::vector<Pose2> states;
    std::vector<Twist> controls;
    for (int t = 0; t < 10; ++t) {
      states.push_back({batch.x(k, t), batch.y(k, t), batch.yaw(k, t)});
      controls.push_back({batch.v(k, t), batch.w(k, t)});
    }
    const TrajectoryCostBreakdown b = cost.evaluate(states, controls, context);
    // alpha S = 3 * mean(v) * scale = 3 * 0.1 (k + 1) * 2.
    EXPECT_NEAR(b.term("speed"), 3.0 * 0.1 * (k + 1) * 2.0, 1e-5) << k;
    EXPECT_FLOAT_EQ(total[k], static_cast<float>(b.total)) << k;
  }
  // Without the term the totals drop by exactly its share.
  CostParams off = p;
  off.term("speed").enabled = false;
  const TerrainCostModel model_off(map, layers, off);
  EXPECT_LT(model_off.termIndex("speed"), 0);
  Eigen::ArrayXf total_off;
  CostScratch scratch_off = TrajectoryCost(model_off).makeScratch(4);
  TrajectoryCost(model_off).evaluate(batch, context, scratch_off, total_off);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(total[k] - total_off[k], 0.6 * (k + 1), 1e-4) << k;
}

}  // namespace
}  // namespace terranav
