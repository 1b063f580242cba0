// Controller presets: the authors' sets load as translated, the robot owns footprint and
// limits, a preset tuned for another robot is an error naming both files unless it overrides
// the value by name, the resolved text reads back, and the step preset differs from
// terranav_st by its step term only.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/error.hpp"
#include "terranav/planners/local/controller_preset.hpp"

namespace terranav {
namespace {

const std::string kDir = std::string(TERRANAV_SOURCE_DIR) + "/scenarios/";

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ControllerPreset, AuthorsPresetsLoadAsTranslated) {
  const ControllerPreset sr = loadControllerPreset(kDir + "controllers/authors_sr.yaml");
  const ControllerPreset st = loadControllerPreset(kDir + "controllers/authors_st.yaml");
  EXPECT_EQ(sr.mppi.batch_size, 200);
  EXPECT_EQ(sr.mppi.time_steps, 50);
  EXPECT_EQ(sr.mppi.iteration_count, 3);
  EXPECT_DOUBLE_EQ(sr.mppi.temperature, 0.25);
  EXPECT_DOUBLE_EQ(sr.mppi.wz_std, 0.5);
  EXPECT_DOUBLE_EQ(sr.costs.term("roughness").weight, 1000.0);
  EXPECT_DOUBLE_EQ(sr.costs.term("goal").weight, 30.0);
  EXPECT_DOUBLE_EQ(st.costs.term("slope_traversability").weight, 20.0);
  EXPECT_DOUBLE_EQ(st.costs.term("slope_traversability").param("inflation_radius"), 0.75);
  EXPECT_EQ(sr.costs.method, TerrainMethod::kSlopeRoughness);
  EXPECT_EQ(st.costs.method, TerrainMethod::kSlopeTraversability);
  EXPECT_DOUBLE_EQ(st.terrain.sock_delta_m, 0.15);
}

TEST(ControllerPreset, TheRobotOwnsFootprintAndLimits) {
  const ControllerPreset sr = loadControllerPreset(kDir + "controllers/authors_sr.yaml");
  const RobotParams disk = loadRobotParams(kDir + "robots/mppi_disk.yaml");
  const RobotParams sim = loadRobotParams(kDir + "robots/sim_robot.yaml");
  for (const RobotParams& robot : {disk, sim}) {
    const ControllerSetup s = resolveController(sr, robot);
    EXPECT_DOUBLE_EQ(s.terrain.analysis.footprint_radius_m, robot.footprint_radius_m);
    EXPECT_DOUBLE_EQ(s.terrain.costs.footprint_radius_m, robot.footprint_radius_m);
    EXPECT_DOUBLE_EQ(s.terrain.costs.slope_crit_rad, robot.max_slope_rad);
    EXPECT_DOUBLE_EQ(s.terrain.robot.footprint_radius_m, robot.footprint_radius_m);
    EXPECT_DOUBLE_EQ(s.mppi.limits.v_max_mps, robot.max_v_mps);
    EXPECT_DOUBLE_EQ(s.mppi.limits.w_acc_max, robot.max_w_acc_radps2);
    EXPECT_TRUE(s.terrain.overrides.empty());
  }
  EXPECT_DOUBLE_EQ(resolveController(sr, sim).terrain.costs.footprint_radius_m, 0.2);
}

TEST(ControllerPreset, APresetTunedForAnotherRobotNamesBothFiles) {
  const std::string preset =
      writeTemp("terranav_tuned_for_disk.yaml", "name: tuned\nrobot: {footprint_radius_m: 0.3}\n");
  const std::string robot_file = kDir + "robots/sim_robot.yaml";
  const RobotParams sim = loadRobotParams(robot_file);
  try {
    resolveController(loadControllerPreset(preset), sim);
    FAIL() << "a preset tuned for 0.3 m ran on the 0.2 m robot";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(preset), std::string::npos) << m;
    EXPECT_NE(m.find(robot_file), std::string::npos) << m;
    EXPECT_NE(m.find("footprint_radius_m"), std::string::npos) << m;
  }
  // The same robot is fine.
  EXPECT_NO_THROW(resolveController(loadControllerPreset(preset),
                                    loadRobotParams(kDir + "robots/mppi_disk.yaml")));
}

TEST(ControllerPreset, AnExplicitOverrideReplacesTheRobotValueAndIsRecorded) {
  const std::string preset =
      writeTemp("terranav_override.yaml",
                "name: wide\nrobot_overrides: {footprint_radius_m: 0.3, max_v_mps: 0.4}\n");
  const RobotParams sim = loadRobotParams(kDir + "robots/sim_robot.yaml");
  const ControllerSetup s = resolveController(loadControllerPreset(preset), sim);
  EXPECT_DOUBLE_EQ(s.terrain.costs.footprint_radius_m, 0.3);
  EXPECT_DOUBLE_EQ(s.terrain.analysis.footprint_radius_m, 0.3);
  EXPECT_DOUBLE_EQ(s.mppi.limits.v_max_mps, 0.4);
  ASSERT_EQ(s.terrain.overrides.size(), 2u);
  const std::string described = s.terrain.describeRobot();
  EXPECT_NE(described.find("footprint_radius_m 0.2 -> 0.3"), std::string::npos) << described;
  EXPECT_NE(described.find(preset), std::string::npos) << described;
  // An override outside the robot's keys or range is refused with the key.
  EXPECT_THROW(loadControllerPreset(
                   writeTemp("terranav_bad_override.yaml", "robot_overrides: {wheels: 6}\n")),
               InputError);
  EXPECT_THROW(resolveController(
                   loadControllerPreset(writeTemp("terranav_neg_override.yaml",
                                                  "robot_overrides: {footprint_radius_m: -1}\n")),
                   sim),
               InputError);
}

TEST(ControllerPreset, ResolvedTextReadsBackAsTheSamePreset) {
  const ControllerPreset st = loadControllerPreset(kDir + "controllers/terranav_st.yaml");
  const RobotParams disk = loadRobotParams(kDir + "robots/mppi_disk.yaml");
  const ControllerSetup s = resolveController(st, disk);
  const std::string text = toYaml(st, s);
  const std::string path = writeTemp("terranav_roundtrip.yaml", text);
  const ControllerPreset back = loadControllerPreset(path);
  const ControllerSetup s2 = resolveController(back, disk);  // its robot: section matches
  EXPECT_EQ(toYaml(back, s2), text);
  EXPECT_NE(text.find("inflation_radius: 0.5"), std::string::npos) << text;
  EXPECT_THROW(resolveController(back, loadRobotParams(kDir + "robots/sim_robot.yaml")),
               InputError);
}

TEST(ControllerPreset, TheStepPresetIsTerranavStWithTheStepTerm) {
  const ControllerPreset st = loadControllerPreset(kDir + "controllers/terranav_st.yaml");
  const ControllerPreset step = loadControllerPreset(kDir + "controllers/terranav_st_step.yaml");
  EXPECT_EQ(step.name, "terranav_st_step");
  const TermSettings& term = step.costs.term("step");
  EXPECT_TRUE(term.enabled);
  EXPECT_DOUBLE_EQ(term.weight, 500.0);
  EXPECT_DOUBLE_EQ(term.param("critical_m"), 0.02);
  EXPECT_FALSE(st.costs.term("step").enabled);
  // Every other term and the MPPI and Sock settings as in terranav_st.
  for (std::size_t i = 0; i < st.costs.terms.size(); ++i) {
    const TermSettings &a = st.costs.terms[i], &b = step.costs.terms[i];
    if (std::string(a.spec->name) == "step") continue;
    EXPECT_EQ(a.enabled, b.enabled) << a.spec->name;
    EXPECT_EQ(a.weight, b.weight) << a.spec->name;
    EXPECT_EQ(a.power, b.power) << a.spec->name;
    EXPECT_EQ(a.values, b.values) << a.spec->name;
  }
  EXPECT_EQ(step.costs.method, st.costs.method);
  EXPECT_EQ(step.mppi.batch_size, st.mppi.batch_size);
  EXPECT_EQ(step.mppi.predefined_every_step, st.mppi.predefined_every_step);
  EXPECT_DOUBLE_EQ(step.terrain.sock_delta_m, st.terrain.sock_delta_m);
  // Resolved, it asks the analysis for the neighbour step layer (terranav_st does not).
  const RobotParams disk = loadRobotParams(kDir + "robots/mppi_disk.yaml");
  EXPECT_TRUE(resolveController(step, disk).terrain.analysis.neighbour_step_layer);
  EXPECT_FALSE(resolveController(st, disk).terrain.analysis.neighbour_step_layer);
  // The critical value is the robot's ground clearance, as the preset's header says.
  EXPECT_DOUBLE_EQ(term.param("critical_m"), disk.clearance_m);
}

}  // namespace
}  // namespace terranav
