// bench table2 end to end on a short budget: the files are written, the outcome table names the
// paper's claims, a rerun resumes every run from the store, the event detector finds the pit,
// the ledge and a brick on hand-made trajectories, the verdicts' thresholds, the report's
// feature boxes agree with sim_world, and bad options are rejected by name.

#include <cmath>
#include <filesystem>
#include <functional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../../src/experiments/table2_records.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/table2.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

Table2Options quickOptions(const std::string& dir) {
  Table2Options o;
  o.source_dir = TERRANAV_SOURCE_DIR;
  o.output_dir = dir;
  o.methods = {"dwa"};
  o.references = {"route"};
  o.seeds = 1;
  o.time_limit_s = 20.0;
  return o;
}

TEST(Table2, WritesTheTablesAndResumes) {
  const std::string dir = (fs::temp_directory_path() / "terranav_table2_itest").string();
  fs::remove_all(dir);
  std::ostringstream progress;
  const Table2Summary first = runTable2(quickOptions(dir), progress);
  EXPECT_EQ(first.runs, 1);
  EXPECT_EQ(first.computed, 1);
  for (const char* f : {"table2.md", "runs.csv", "README.md", "table2_route.png"})
    EXPECT_TRUE(fs::exists(dir + "/" + f)) << f;
  EXPECT_NE(first.markdown.find("DWA stops at a brick"), std::string::npos);
  EXPECT_NE(first.markdown.find("26.2 m / 114 s / 21 ms"), std::string::npos) << first.markdown;
  // The README's command makes the same runs: the options given are in it.
  const std::string readme = readFile(dir + "/README.md");
  EXPECT_NE(readme.find("--methods dwa --references route --seeds 1 --plant kinematic "
                        "--time-limit 20\n"),
            std::string::npos)
      << readme;
  const std::string csv = readFile(dir + "/runs.csv");
  std::ostringstream again;
  const Table2Summary second = runTable2(quickOptions(dir), again);
  EXPECT_EQ(second.resumed, 1);
  EXPECT_EQ(second.computed, 0);
  EXPECT_EQ(readFile(dir + "/runs.csv"), csv);  // the resumed run reports the same numbers
  fs::remove_all(dir);
}

TEST(Table2, DetectsThePitTheLedgeAndABrick) {
  table2::WorldFeatures f;
  f.pit = {{0.3, 1.34}, {0.6, 1.64}};
  f.ledge = {{-0.6, 1.4}, {-0.56, 1.6}};
  f.steep_ramp = {{1.5, 1.0}, {2.1, 2.0}};
  f.bricks = {{{1.0, -2.0}, {1.2, -1.6}}};
  f.robot_half_diagonal_m = 0.15;
  table2::RunRecord along_platform;
  along_platform.trajectory = {{-1.0, 1.5, 0.0}, {0.0, 1.5, 0.0}, {0.45, 1.5, 0.0}};
  table2::detectEvents(f, along_platform);
  EXPECT_TRUE(along_platform.crossed_ledge);
  EXPECT_TRUE(along_platform.entered_pit);
  EXPECT_FALSE(along_platform.touched_brick);
  EXPECT_FALSE(along_platform.entered_steep_ramp);
  table2::RunRecord beside;
  beside.trajectory = {{-1.0, 1.2, 0.0}, {0.0, 1.2, 0.0}, {0.9, -1.8, 0.0}};
  table2::detectEvents(f, beside);
  EXPECT_FALSE(beside.crossed_ledge);
  EXPECT_FALSE(beside.entered_pit);
  EXPECT_TRUE(beside.touched_brick);  // 0.1 m from the brick's side
  EXPECT_NEAR(beside.end_to_brick_m, 0.1, 1e-9);
  // The stored text reads back.
  table2::RunRecord back;
  ASSERT_TRUE(table2::RunRecord::parse(beside.serialise(), back));
  EXPECT_EQ(back.trajectory.size(), 3u);
  EXPECT_TRUE(back.touched_brick);
}

TEST(Table2, VerdictsNeedEveryRunOrAClearMajority) {
  EXPECT_EQ(table2::outcomeVerdict(30, 30), "reproduced");
  EXPECT_EQ(table2::outcomeVerdict(56, 60), "reproduced in most runs");
  EXPECT_EQ(table2::outcomeVerdict(21, 30), "reproduced in most runs");  // Wilson low 0.52
  EXPECT_EQ(table2::outcomeVerdict(20, 30), "partly");                   // Wilson low 0.49
  EXPECT_EQ(table2::outcomeVerdict(1, 30), "partly");
  EXPECT_EQ(table2::outcomeVerdict(0, 30), "**not reproduced**");
}

TEST(Table2, FeatureBoxesMatchTheWorld) {
  // The report's pit, ledge and steep ramp are the primitives of scenarios/sim_world.yaml: every
  // cell inside the pit lies 2.5 cm below the platform, inside the ledge 1.5 cm above it, and
  // the steep ramp falls at 0.59 rad along x; there are five bricks.
  const Scenario s =
      loadScenario(std::string(TERRANAV_SOURCE_DIR) + "/scenarios/sim_world.yaml", {});
  const table2::WorldFeatures f = table2::sim_worldFeatures(s);
  const double r = s.map.resolution();
  const auto each = [&](const Box2& b, const std::function<void(const Eigen::Vector2d&)>& fn) {
    for (double x = b.min.x() + 0.5 * r; x < b.max.x(); x += r)
      for (double y = b.min.y() + 0.5 * r; y < b.max.y(); y += r) fn({x, y});
  };
  int pit = 0, ledge = 0;
  each(f.pit, [&](const Eigen::Vector2d& p) {
    EXPECT_NEAR(*s.map.cellHeightAt(p), 0.375, 1e-6) << p.transpose();
    ++pit;
  });
  each(f.ledge, [&](const Eigen::Vector2d& p) {
    EXPECT_NEAR(*s.map.cellHeightAt(p), 0.415, 1e-6) << p.transpose();
    ++ledge;
  });
  EXPECT_GE(pit, 200);
  EXPECT_GE(ledge, 10);
  const Eigen::Vector2d mid = 0.5 * (f.steep_ramp.min + f.steep_ramp.max);
  const double drop = *s.map.heightAt(mid - Eigen::Vector2d(0.1, 0)) -
                      *s.map.heightAt(mid + Eigen::Vector2d(0.1, 0));
  EXPECT_NEAR(std::atan(drop / 0.2), 0.59, 1e-3);
  EXPECT_EQ(f.bricks.size(), 5u);
}

TEST(Table2, RejectsUnknownMethodsAndReferences) {
  Table2Options o = quickOptions("x");
  o.methods = {"teb"};
  EXPECT_THROW(o.validate(), InputError);
  o = quickOptions("x");
  o.references = {"astar"};
  EXPECT_THROW(o.validate(), InputError);
  o = quickOptions("x");
  o.seeds = 0;
  EXPECT_THROW(o.validate(), InputError);
  for (const char* bad : {"0.1", "-0.01", "nan", "slow"}) {
    o = quickOptions("x");
    o.command_delay = bad;
    EXPECT_THROW(o.validate(), InputError) << bad;
  }
}

TEST(Table2, ThePaperDelaysAreItsStepTimes) {
  Table2Options o = quickOptions("x");
  EXPECT_EQ(table2CommandDelay(o, "mppi_st"), 0.0);
  o.command_delay = "paper";
  EXPECT_EQ(table2CommandDelay(o, "mppi_sr"), 0.021);
  EXPECT_EQ(table2CommandDelay(o, "mppi_st"), 0.090);
  EXPECT_EQ(table2CommandDelay(o, "dwa"), 0.0);
  o.command_delay = "0.05";
  EXPECT_EQ(table2CommandDelay(o, "dwa"), 0.05);
}

}  // namespace
}  // namespace terranav
