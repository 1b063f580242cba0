// Planner parameters from YAML ({planner: {parameter: value}}, `terranav plan --planner-params`):
// applyPlannerParams sets OMPL parameters by name and turns an unknown key, a value OMPL rejects
// or a non-mapping into an InputError naming the file, the key path and the bad value.

#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/util/Console.h>

#include "../terrain/test_support.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"

namespace terranav {
namespace {

class PlannerParams : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }

  // 2 m x 2 m flat ground at 5 cm.
  PlannerParams() {
    GridGeometry g;
    g.resolution = 0.05;
    g.size_x = 40;
    g.size_y = 40;
    ctx_ = std::make_unique<TerrainPlanningContext>(
        ElevationMap(g, Eigen::MatrixXf::Zero(g.size_x, g.size_y)), TerrainSetup{});
    si_ = makeSpaceInformation(*ctx_);
  }

  ompl::base::PlannerPtr planner(const std::string& name) const {
    return makePlanner(name, si_, *ctx_);
  }

  // The mapping under `planner` in a parameter file `params.yaml` with the given text.
  static ConfigNode section(const std::string& text, const std::string& planner) {
    return ConfigNode::parse(text, "params.yaml").child(planner);
  }

  std::unique_ptr<TerrainPlanningContext> ctx_;
  ompl::base::SpaceInformationPtr si_;
};

TEST_F(PlannerParams, UnknownKeyNamesFileKeyPathAndValidNames) {
  const auto p = planner("rrtconnect");
  const ConfigNode params = section("rrtconnect:\n  bogus_range: 0.5\n", "rrtconnect");
  expectInputError([&] { applyPlannerParams(*p, params); },
                   {"params.yaml", "rrtconnect.bogus_range", "bogus_range", "intermediate_states"});
}

TEST_F(PlannerParams, RejectedValueNamesTheValue) {
  // OMPL rejects (setParam returns false) a value its integer parser cannot read.
  const auto p = planner("rrtstar");
  std::string before, after;
  ASSERT_TRUE(p->params().getParam("number_sampling_attempts", before));
  const ConfigNode params = section("rrtstar:\n  number_sampling_attempts: abc\n", "rrtstar");
  expectInputError([&] { applyPlannerParams(*p, params); },
                   {"params.yaml", "rrtstar.number_sampling_attempts", "abc", "rejected"});
  ASSERT_TRUE(p->params().getParam("number_sampling_attempts", after));
  EXPECT_EQ(after, before);
}

// OMPL 1.5.2's real-valued parameters throw ("Failed converting string to real number")
// instead of returning false from setParam; applyPlannerParams turns that into an InputError.
TEST_F(PlannerParams, UnreadableRealValueNamesTheValue) {
  const auto p = planner("rrtconnect");
  const ConfigNode params = section("rrtconnect:\n  range: abc\n", "rrtconnect");
  expectInputError([&] { applyPlannerParams(*p, params); },
                   {"params.yaml", "rrtconnect.range", "abc"});
}

TEST_F(PlannerParams, ValidValueIsApplied) {
  const auto p = planner("rrtstar");
  applyPlannerParams(*p, section("rrtstar:\n  range: 0.5\n  goal_bias: 0.1\n", "rrtstar"));
  std::string range, goal_bias;
  ASSERT_TRUE(p->params().getParam("range", range));
  ASSERT_TRUE(p->params().getParam("goal_bias", goal_bias));
  EXPECT_DOUBLE_EQ(std::stod(range), 0.5);
  EXPECT_DOUBLE_EQ(std::stod(goal_bias), 0.1);
}

TEST_F(PlannerParams, NonMappingIsAnError) {
  const auto p = planner("rrtstar");
  expectInputError([&] { applyPlannerParams(*p, section("rrtstar: 0.5\n", "rrtstar")); },
                   {"params.yaml", "rrtstar", "mapping"});
  expectInputError([&] { applyPlannerParams(*p, section("rrtstar: [range, 0.5]\n", "rrtstar")); },
                   {"params.yaml", "rrtstar", "mapping"});
}

TEST_F(PlannerParams, NestedValueIsAnError) {
  const auto p = planner("rrtstar");
  expectInputError(
      [&] { applyPlannerParams(*p, section("rrtstar:\n  range: [0.5, 1]\n", "rrtstar")); },
      {"params.yaml", "rrtstar.range"});
}

}  // namespace
}  // namespace terranav
