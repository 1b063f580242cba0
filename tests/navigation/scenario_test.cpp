// Scenario files and the terrain builder: every shipped scenario loads and is deterministic, the
// procedural versions of the paper's maps have the paper's geometry, primitives match their
// closed forms, the task generator is seeded and respects its constraints, and bad files give
// InputErrors naming the key.

#include <gtest/gtest.h>

#include "../terrain/test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "terranav/core/error.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/terrain/map_io.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

std::string scenarioDir() { return std::string(TERRANAV_SOURCE_DIR) + "/scenarios"; }

ScenarioContext authorsContext() { return ScenarioContext{authorsDataDir()}; }

bool sameMap(const ElevationMap& a, const ElevationMap& b) {
  if (a.sizeX() != b.sizeX() || a.sizeY() != b.sizeY()) return false;
  if (a.geometry().origin != b.geometry().origin || a.resolution() != b.resolution()) return false;
  for (int iy = 0; iy < a.sizeY(); ++iy)
    for (int ix = 0; ix < a.sizeX(); ++ix) {
      if (a.isKnown(ix, iy) != b.isKnown(ix, iy)) return false;
      if (a.isKnown(ix, iy) && a.at(ix, iy) != b.at(ix, iy)) return false;
    }
  return true;
}

bool sameTasks(const std::vector<NavTask>& a, const std::vector<NavTask>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const NavTask &s = a[i], &t = b[i];
    if (s.id != t.id || s.start.x != t.start.x || s.start.y != t.start.y ||
        s.start.yaw != t.start.yaw || s.goal.x != t.goal.x || s.goal.y != t.goal.y ||
        s.goal.yaw != t.goal.yaw)
      return false;
  }
  return true;
}

using ScenarioTest = TempFolderTest;

// A 4 x 2 m flat map at 0.1 m with the given primitives (YAML flow list items).
std::string flatScenario(const std::string& primitives, const std::string& extra = "") {
  return "seed: 5\nterrain:\n  size: [4.0, 2.0]\n  resolution: 0.1\n  base_height: 1.0\n"
         "  primitives:\n" +
         primitives + extra;
}

TEST_F(ScenarioTest, EveryShippedScenarioLoadsAndIsDeterministic) {
  const ScenarioContext context = authorsContext();
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(scenarioDir())) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string file = entry.path().string();
    SCOPED_TRACE(file);
    const bool authors = entry.path().stem().string().rfind("authors_", 0) == 0;
    if (authors && context.authors_data_dir.empty()) {
      expectInputError([&] { loadScenario(file, context); },
                       {"terrain.map", "TERRANAV_AUTHORS_DATA"});
      continue;
    }
    const Scenario a = loadScenario(file, context);
    const Scenario b = loadScenario(file, context);
    EXPECT_FALSE(a.name.empty());
    EXPECT_FALSE(a.description.empty());
    EXPECT_GT(a.map.knownCount(), 0);
    EXPECT_FALSE(a.tasks.empty());
    EXPECT_TRUE(fs::exists(a.robot_file)) << a.robot_file;
    EXPECT_TRUE(sameMap(a.map, b.map));
    EXPECT_TRUE(sameTasks(a.tasks, b.tasks));
    ++checked;
  }
  EXPECT_GE(checked, 4);  // cone, ramp, pits, sim_world at least
}

TEST_F(ScenarioTest, AuthorsScenariosWrapTheirMapsAndTasksWhenDataIsSet) {
  const ScenarioContext context = authorsContext();
  if (context.authors_data_dir.empty())
    GTEST_SKIP() << "TERRANAV_AUTHORS_DATA is empty: authors' data not available";
  const Scenario s = loadScenario(scenarioDir() + "/authors_map_1.yaml", context);
  EXPECT_EQ(s.map.sizeX(), 200);
  EXPECT_EQ(s.tasks.size(), 100u);
  EXPECT_DOUBLE_EQ(s.tasks[0].start.x, 4.5);
  EXPECT_FLOAT_EQ(*s.map.cellHeightAt({0.0, 0.0}), 2.5f);
}

TEST_F(ScenarioTest, ConeScenarioHasThePapersCone) {
  const Scenario s = loadScenario(scenarioDir() + "/cone.yaml", {});
  EXPECT_EQ(s.map.sizeX(), 200);
  EXPECT_EQ(s.map.sizeY(), 200);
  EXPECT_NEAR(*s.map.heightAt({0.0, 0.0}), 2.5, 1e-6);
  EXPECT_NEAR(*s.map.heightAt({1.4, 0.0}), 2.5, 1e-6);  // top radius 1.5 m
  // Flank: h (3.5 - r) / 2, so 1.25 m at r = 2.5 m in any direction.
  EXPECT_NEAR(*s.map.heightAt({2.5, 0.0}), 1.25, 0.01);
  EXPECT_NEAR(*s.map.heightAt({0.0, -2.5}), 1.25, 0.01);
  EXPECT_NEAR(*s.map.heightAt({2.5 / std::sqrt(2.0), 2.5 / std::sqrt(2.0)}), 1.25, 0.01);
  EXPECT_NEAR(*s.map.heightAt({3.6, 0.0}), 0.0, 1e-6);  // base radius 3.5 m
  EXPECT_NEAR(*s.map.heightAt({-4.9, 4.9}), 0.0, 1e-6);
  // Authors' pattern: start (4.5, 0), goals on x = -4.5 with |y| <= 4.5, facing the goal.
  ASSERT_EQ(s.tasks.size(), 100u);
  double min_y = 1e9, max_y = -1e9;
  for (const auto& t : s.tasks) {
    EXPECT_DOUBLE_EQ(t.start.x, 4.5);
    EXPECT_DOUBLE_EQ(t.start.y, 0.0);
    EXPECT_DOUBLE_EQ(t.goal.x, -4.5);
    EXPECT_LE(std::abs(t.goal.y), 4.5);
    EXPECT_NEAR(t.start.yaw, std::atan2(t.goal.y - t.start.y, t.goal.x - t.start.x), 1e-12);
    min_y = std::min(min_y, t.goal.y);
    max_y = std::max(max_y, t.goal.y);
  }
  EXPECT_LT(min_y, -3.0);  // spread over the goal line, not collapsed
  EXPECT_GT(max_y, 3.0);
}

TEST_F(ScenarioTest, RampScenarioHasThePapersSurfacesAndRamp) {
  const Scenario s = loadScenario(scenarioDir() + "/ramp.yaml", {});
  EXPECT_EQ(s.map.sizeX(), 240);
  EXPECT_EQ(s.map.sizeY(), 160);
  EXPECT_NEAR(*s.map.cellHeightAt({5.5, 0.0}), 0.5, 1e-6);      // upper surface at +x
  EXPECT_NEAR(*s.map.cellHeightAt({-5.5, 0.0}), 0.0, 1e-6);     // lower ground
  EXPECT_NEAR(*s.map.cellHeightAt({0.525, 3.025}), 0.0, 1e-6);  // beside the ramp: cliff
  EXPECT_NEAR(*s.map.cellHeightAt({1.525, 3.025}), 0.5, 1e-6);
  // Ramp: 0.1 m rise per metre from x = -4 to x = 1 (slope atan(0.1) ~ 0.1 rad).
  EXPECT_NEAR(*s.map.heightAt({-1.5, 0.0}), 0.25, 1e-5);
  EXPECT_NEAR(*s.map.heightAt({-0.5, 1.5}) - *s.map.heightAt({-2.5, 1.5}), 0.2, 1e-5);
  EXPECT_NEAR(*s.map.cellHeightAt({-1.5, 2.1}), 0.0, 1e-6);  // 4 m wide: |y| <= 2
  for (const auto& t : s.tasks) {
    EXPECT_DOUBLE_EQ(t.start.x, -5.5);
    EXPECT_DOUBLE_EQ(t.goal.x, 5.5);
  }
}

TEST_F(ScenarioTest, PitsScenarioHasTwoShallowPits) {
  const Scenario s = loadScenario(scenarioDir() + "/pits.yaml", {});
  EXPECT_EQ(s.map.sizeX(), 240);
  EXPECT_EQ(s.map.sizeY(), 100);
  EXPECT_NEAR(*s.map.cellHeightAt({1.5, 1.2}), -0.05, 1e-6);
  EXPECT_NEAR(*s.map.cellHeightAt({-1.5, -1.2}), -0.05, 1e-6);
  EXPECT_NEAR(*s.map.cellHeightAt({1.5, -1.2}), 0.0, 1e-6);
  EXPECT_NEAR(*s.map.cellHeightAt({0.0, 0.0}), 0.0, 1e-6);
  // Each pit is 0.5 x 2.5 m: 10 x 50 cells of 0.05 m, 1000 cells in all.
  EXPECT_EQ((s.map.elevation().array() < -0.01f).count(), 1000);
  EXPECT_EQ(s.tasks.size(), 100u);
}

TEST_F(ScenarioTest, SimWorldHasPlatformRampsAndATenSegmentRoute) {
  const Scenario s = loadScenario(scenarioDir() + "/sim_world.yaml", {});
  EXPECT_DOUBLE_EQ(s.map.resolution(), 0.02);
  EXPECT_NEAR(*s.map.cellHeightAt({0.01, 1.21}), 0.4, 1e-6);     // platform
  EXPECT_NEAR(*s.map.cellHeightAt({0.45, 1.51}), 0.375, 1e-6);   // pit, 2.5 cm
  EXPECT_NEAR(*s.map.cellHeightAt({-0.19, 1.51}), 0.415, 1e-6);  // ledge, 1.5 cm
  // Gentle ramp 0.12 rad and steep ramp 0.59 rad (slopes measured on the map).
  const double gentle = (*s.map.heightAt({0.0, 0.0}) - *s.map.heightAt({0.0, -2.0})) / 2.0;
  EXPECT_NEAR(std::atan(gentle), 0.12, 1e-3);
  const double steep = (*s.map.heightAt({1.6, 1.5}) - *s.map.heightAt({2.0, 1.5})) / 0.4;
  EXPECT_NEAR(std::atan(steep), 0.59, 1e-3);
  // Ten segments, closed: the last goal is the first start.
  ASSERT_EQ(s.tasks.size(), 10u);
  ASSERT_EQ(s.route.size(), 11u);
  EXPECT_DOUBLE_EQ(s.tasks.back().goal.x, s.tasks.front().start.x);
  EXPECT_DOUBLE_EQ(s.tasks.back().goal.y, s.tasks.front().start.y);
  for (std::size_t i = 0; i + 1 < s.tasks.size(); ++i)
    EXPECT_DOUBLE_EQ(s.tasks[i].goal.x, s.tasks[i + 1].start.x);
  // Segments 4..8 each cross a brick (8 to 27 cm): sample the straight segment.
  const double bricks[] = {0.08, 0.12, 0.17, 0.22, 0.27};
  for (int k = 0; k < 5; ++k) {
    const NavTask& t = s.tasks[4 + k];
    double highest = 0.0;
    for (int j = 0; j <= 200; ++j) {
      const double f = j / 200.0;
      const Eigen::Vector2d p = (1 - f) * t.start.position() + f * t.goal.position();
      highest = std::max(highest, *s.map.cellHeightAt(p));
    }
    EXPECT_NEAR(highest, bricks[k], 1e-6) << "segment " << 4 + k;
  }
  EXPECT_EQ(s.robot_name, "sim_robot");
  EXPECT_EQ(s.robot.name, "sim_robot");
  EXPECT_DOUBLE_EQ(s.robot.footprint_radius_m, 0.2);
}

TEST_F(ScenarioTest, SimWorldBoxesAndTheLedgeBecomeSolidsThePitDoesNot) {
  const Scenario s = loadScenario(scenarioDir() + "/sim_world.yaml", {});
  // Platform, ledge and five bricks; the pit digs into the platform, whose solid stops below it.
  ASSERT_EQ(s.solids.size(), 7u);
  EXPECT_NEAR(s.solids[0].top_m, 0.375, 1e-6);
  EXPECT_DOUBLE_EQ(s.solids[0].footprint.min.x(), -1.5);
  const double tops[] = {0.415, 0.08, 0.12, 0.17, 0.22, 0.27};
  for (std::size_t k = 1; k < s.solids.size(); ++k) {
    EXPECT_NEAR(s.solids[k].top_m, tops[k - 1], 1e-6) << "solid " << k;
    EXPECT_LT(s.solids[k].bottom_m, 0.0 + (k == 1 ? 0.4 : 0.0));
  }
}

TEST_F(ScenarioTest, PrimitivesFollowTheirClosedForms) {
  const std::string file =
      write("p.yaml",
            flatScenario("    - {type: plane, slope: [0.1, -0.2], height: 0.5}\n"
                         "    - {type: box, min: [0.0, 0.0], max: [0.5, 0.5], top: 3.0}\n"
                         "    - {type: box, min: [-1.0, 0.0], max: [-0.5, 0.5], top: 0.2}\n"
                         "    - {type: pit, min: [1.0, -0.5], max: [1.5, 0.0], depth: 0.3}\n"
                         "    - {type: plateau, min: [-2, -1], max: [-1.5, -0.5], height: 0.7}\n"
                         "    - {type: ramp, from: [0.5, -1.0], to: [1.5, -1.0], width: 0.4, "
                         "rise: 0.5, combine: set}\n"));
  const ElevationMap m = loadScenario(file, {}).map;
  const auto plane = [](double x, double y) { return 1.0 + 0.5 + 0.1 * x - 0.2 * y; };
  EXPECT_NEAR(*m.cellHeightAt({1.85, 0.75}), plane(1.85, 0.75), 1e-6);
  EXPECT_NEAR(*m.cellHeightAt({0.25, 0.25}), 3.0, 1e-6);                  // raised block
  EXPECT_NEAR(*m.cellHeightAt({-0.75, 0.25}), plane(-0.75, 0.25), 1e-6);  // block below ground
  EXPECT_NEAR(*m.cellHeightAt({1.25, -0.25}), plane(1.25, -0.25) - 0.3, 1e-6);  // pit
  EXPECT_NEAR(*m.cellHeightAt({-1.75, -0.75}), plane(-1.75, -0.75) + 0.7, 1e-6);
  EXPECT_NEAR(*m.cellHeightAt({0.95, -0.95}), 0.5 * 0.45, 1e-6);  // ramp, set: 0.5 t
}

TEST_F(ScenarioTest, SeededPrimitivesAreReproducibleAndSeedDependent) {
  const std::string prims =
      "    - {type: bumps, count: 6, amplitude: [-0.2, 0.3], radius: [0.1, 0.3]}\n"
      "    - {type: noise, amplitude: 0.05, cell: 0.5}\n"
      "    - {type: noise, amplitude: 0.01}\n";
  const ElevationMap a = loadScenario(write("a.yaml", flatScenario(prims)), {}).map;
  const ElevationMap b = loadScenario(write("b.yaml", flatScenario(prims)), {}).map;
  EXPECT_TRUE(sameMap(a, b));
  std::string other = flatScenario(prims);
  other.replace(other.find("seed: 5"), 7, "seed: 6");
  const ElevationMap c = loadScenario(write("c.yaml", other), {}).map;
  EXPECT_FALSE(sameMap(a, c));
  const auto range = *a.heightRange();
  EXPECT_LT(range.first, 1.0f);  // something was drawn both ways
  EXPECT_GT(range.second, 1.0f);
  EXPECT_GT(range.first, 1.0f - 0.2f * 6 - 0.06f);
}

TEST_F(ScenarioTest, GeneratorIsSeededAndKeepsItsConstraints) {
  // Left half unknown (NODATA) in a map file next to the scenario: no task may land there.
  std::string asc =
      "ncols 40\nnrows 20\nxllcorner -2\nyllcorner -1\ncellsize 0.1\n"
      "NODATA_value -9999\n";
  for (int row = 0; row < 20; ++row) {
    for (int col = 0; col < 40; ++col) asc += (col < 20 ? "-9999 " : "0.5 ");
    asc += "\n";
  }
  write("maps/half.asc", asc);
  const std::string text =
      "seed: 9\nterrain: {map: maps/half.asc}\ntasks:\n  generate:\n    count: 50\n"
      "    start_region: [-1.9, 1.9, -0.9, 0.9]\n    goal_region: [-1.9, 1.9, -0.9, 0.9]\n"
      "    min_distance: 0.8\n";
  const Scenario a = loadScenario(write("gen.yaml", text), {});
  const Scenario b = loadScenario(write("gen2.yaml", text), {});
  ASSERT_EQ(a.tasks.size(), 50u);
  EXPECT_TRUE(sameTasks(a.tasks, b.tasks));
  for (const auto& t : a.tasks) {
    EXPECT_GE(t.start.x, 0.0);
    EXPECT_GE(t.goal.x, 0.0);
    EXPECT_GE(distance(t.start, t.goal), 0.8);
  }
  std::string reseeded = text;
  reseeded.replace(reseeded.find("count: 50"), 9, "count: 50\n    seed: 77");
  EXPECT_FALSE(sameTasks(a.tasks, loadScenario(write("gen3.yaml", reseeded), {}).tasks));
  // Impossible constraint: a clear error naming the key.
  std::string impossible = text;
  impossible.replace(impossible.find("min_distance: 0.8"), 17, "min_distance: 10");
  expectInputError([&] { loadScenario(write("gen4.yaml", impossible), {}); },
                   {"gen4.yaml", "tasks.generate.count", "could not place"});
}

TEST_F(ScenarioTest, TaskListAndRelativeMapPaths) {
  write("sub/flat.asc",
        "ncols 4\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3 4\n5 6 7 8\n");
  const std::string file = write(
      "sub/s.yaml",
      "name: tiny\nterrain: {map: flat.asc}\ntasks:\n  list:\n"
      "    - {start: [0.5, 0.5], goal: [3.5, 1.5]}\n    - {start: [3.5, 0.5, 1.0], goal: [0.5, "
      "0.5, -1.0]}\n");
  const Scenario s = loadScenario(file, {});
  EXPECT_EQ(s.name, "tiny");
  EXPECT_EQ(*s.map.cellHeightAt({0.5, 1.5}), 1.0f);
  ASSERT_EQ(s.tasks.size(), 2u);
  EXPECT_NEAR(s.tasks[0].start.yaw, std::atan2(1.0, 3.0), 1e-12);  // no yaw: faces the goal
  EXPECT_DOUBLE_EQ(s.tasks[1].start.yaw, 1.0);
  EXPECT_DOUBLE_EQ(s.tasks[1].goal.yaw, -1.0);
  EXPECT_TRUE(s.robot_file.empty());
}

TEST_F(ScenarioTest, PrimitivesDrawOntoAMapFile) {
  write("base.asc", "ncols 4\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3 4\n5 6 7 8\n");
  const Scenario s =
      loadScenario(write("on_map.yaml",
                         "terrain:\n  map: base.asc\n  primitives:\n"
                         "    - {type: pit, min: [0, 0], max: [2, 1], depth: 0.5}\n"),
                   {});
  EXPECT_FLOAT_EQ(*s.map.cellHeightAt({0.5, 0.5}), 4.5f);
  EXPECT_FLOAT_EQ(*s.map.cellHeightAt({1.5, 0.5}), 5.5f);
  EXPECT_FLOAT_EQ(*s.map.cellHeightAt({2.5, 0.5}), 7.0f);
  EXPECT_FLOAT_EQ(*s.map.cellHeightAt({0.5, 1.5}), 1.0f);
  expectInputError(
      [&] { loadScenario(write("both.yaml", "terrain: {map: base.asc, resolution: 0.1}\n"), {}); },
      {"both.yaml", "terrain.resolution", "not allowed together with `map`"});
}

TEST_F(ScenarioTest, StrictKeysAndClearErrors) {
  expectInputError(
      [&] {
        loadScenario(write("k.yaml", "nmae: x\nterrain: {size: [1, 1], resolution: 0.1}\n"), {});
      },
      {"k.yaml", "nmae", "unknown key",
       "name, description, seed, terrain, tasks, robot, controller"});
  expectInputError(
      [&] {
        loadScenario(
            write("p.yaml",
                  flatScenario("    - {type: cone, base_diameter: 1, height: 1, hieght: 2}\n")),
            {});
      },
      {"p.yaml", "terrain.primitives[0].hieght", "valid keys are", "top_diameter"});
  expectInputError(
      [&] { loadScenario(write("t.yaml", flatScenario("    - {type: volcano}\n")), {}); },
      {"t.yaml", "terrain.primitives[0].type", "unknown primitive type", "'volcano'"});
  expectInputError(
      [&] {
        loadScenario(
            write("n.yaml",
                  flatScenario("    - {type: plateau, min: [0, 0], max: [1, 1], height: .nan}\n")),
            {});
      },
      {"n.yaml", "terrain.primitives[0].height", "finite"});
  expectInputError(
      [&] {
        loadScenario(write("a.yaml", "terrain: {map: 'authors:data/map_1.xml'}\n"),
                     ScenarioContext{});
      },
      {"a.yaml", "terrain.map", "needs the authors' data folder", "TERRANAV_AUTHORS_DATA"});
  expectInputError(
      [&] {
        loadScenario(write("a2.yaml", "terrain: {map: 'authors:data/map_1.xml'}\n"),
                     ScenarioContext{(dir_ / "nowhere").string()});
      },
      {"a2.yaml", "terrain.map", "does not exist"});
  expectInputError(
      [&] {
        loadScenario(write("seed.yaml", "seed: -1\nterrain: {size: [1, 1], resolution: 0.1}\n"),
                     {});
      },
      {"seed.yaml", "seed", "expected an integer", "'-1'"});
  expectInputError([&] { loadScenario(write("m.yaml", "terrain: {map: missing.asc}\n"), {}); },
                   {"m.yaml", "terrain.map", "file not found", "missing.asc"});
  expectInputError(
      [&] {
        loadScenario(
            write("r.yaml", "terrain: {size: [1, 1], resolution: 0.1}\nrobot: no_such_robot\n"),
            {});
      },
      {"r.yaml", "robot", "no robots preset file", "no_such_robot.yaml"});
  expectInputError(
      [&] { loadScenario(write("s.yaml", "terrain: {size: [1.05, 1], resolution: 0.1}\n"), {}); },
      {"s.yaml", "terrain.size", "whole multiple"});
  expectInputError(
      [&] {
        loadScenario(
            write("o.yaml", flatScenario("    - {type: plane}\n",
                                         "tasks:\n  list:\n    - {start: [0, 0], goal: [9, 0]}\n")),
            {});
      },
      {"o.yaml", "tasks task 0", "goal lies off the map"});
  expectInputError(
      [&] {
        loadScenario(
            write("two.yaml",
                  flatScenario("    - {type: plane}\n",
                               "tasks:\n  list: []\n  route: {waypoints: [[0, 0], [1, 0]]}\n")),
            {});
      },
      {"two.yaml", "tasks", "exactly one of file, list, generate, route"});
}

TEST_F(ScenarioTest, LoadMapOrScenarioWrapsABareMap) {
  const std::string file =
      write("field.asc", "ncols 2\nnrows 1\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2\n");
  const Scenario s = loadMapOrScenario(file, {});
  EXPECT_EQ(s.name, "field");
  EXPECT_TRUE(s.tasks.empty());
  EXPECT_EQ(s.map.at(1, 0), 2.0f);
  EXPECT_EQ(loadMapOrScenario(scenarioDir() + "/pits.yaml", {}).name, "pits");
  expectInputError([&] { loadMapOrScenario(write("x.obj", "o"), {}); },
                   {"x.obj", "unknown map format"});
}

TEST_F(ScenarioTest, DefaultAuthorsDataDirPrefersTheEnvironment) {
  const char* saved = std::getenv("TERRANAV_AUTHORS_DATA");
  const std::string restore = saved ? saved : "";
  ::setenv("TERRANAV_AUTHORS_DATA", dir_.c_str(), 1);
  EXPECT_EQ(defaultAuthorsDataDir(), dir_.string());
  // Empty counts as unset: the fallback is ../shared/reference/authors-experiments or "".
  ::setenv("TERRANAV_AUTHORS_DATA", "", 1);
  const std::string fallback = defaultAuthorsDataDir();
  EXPECT_EQ(fallback.empty(), !fs::is_directory("../shared/reference/authors-experiments"));
  if (saved)
    ::setenv("TERRANAV_AUTHORS_DATA", restore.c_str(), 1);
  else
    ::unsetenv("TERRANAV_AUTHORS_DATA");
}

TEST_F(ScenarioTest, ProceduralMapsMatchTheAuthorsMapsWhenDataIsSet) {
  const ScenarioContext context = authorsContext();
  if (context.authors_data_dir.empty())
    GTEST_SKIP() << "TERRANAV_AUTHORS_DATA is empty: authors' data not available";
  const auto maxDifference = [](const ElevationMap& a, const ElevationMap& b) {
    EXPECT_EQ(a.sizeX(), b.sizeX());
    EXPECT_EQ(a.sizeY(), b.sizeY());
    EXPECT_TRUE(a.geometry().origin.isApprox(b.geometry().origin));
    return (a.elevation() - b.elevation()).cwiseAbs().maxCoeff();
  };
  const std::string data = context.authors_data_dir + "/data/";
  // Ramp: same surfaces, cliff and ramp; the authors' ramp profile sits half a cell (2.5 mm of
  // height) higher.
  const float ramp = maxDifference(loadScenario(scenarioDir() + "/ramp.yaml", context).map,
                                   loadElevationMap(data + "map_2.xml"));
  EXPECT_LT(ramp, 0.003f);
  // Cone: same cone; the authors' heights are quantised along the flank.
  const ElevationMap cone = loadScenario(scenarioDir() + "/cone.yaml", context).map;
  const ElevationMap map_1 = loadElevationMap(data + "map_1.xml");
  EXPECT_LT(maxDifference(cone, map_1), 0.1f);
  EXPECT_LT((cone.elevation() - map_1.elevation()).cwiseAbs().mean(), 0.01f);
  // Pits: the paper's 2.5 m pits against the authors' 2.0 m ones: 0.5 x 0.5 m more per pit.
  const ElevationMap pits = loadScenario(scenarioDir() + "/pits.yaml", context).map;
  const ElevationMap map_3 = loadElevationMap(data + "map_3.xml");
  EXPECT_EQ(((pits.elevation() - map_3.elevation()).cwiseAbs().array() > 1e-6f).count(), 200);
}

TEST(TerrainBuilderTest, SingleBumpIsAGaussianAndNoiseStaysWithinItsAmplitude) {
  GridGeometry g;
  g.resolution = 0.1;
  g.size_x = 30;
  g.size_y = 20;
  g.origin = Eigen::Vector2d(-1.5, -1.0);
  ElevationMap map = makeFlatMap(g, 0.0);
  RandomEngine rng(3);
  const Box2 point{{0.25, -0.35}, {0.25, -0.35}};  // pins the centre
  drawBumps(map, 1, 0.4, 0.4, 0.3, 0.3, point, rng, HeightCombine::kAdd);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const double d2 = (g.cellCenter({ix, iy}) - Eigen::Vector2d(0.25, -0.35)).squaredNorm();
      const double expected = 0.4 * std::exp(-d2 / (2 * 0.09));
      ASSERT_NEAR(map.at(ix, iy), expected, 2e-4) << ix << "," << iy;  // 4-sigma cut-off
    }
  for (const double cell : {0.0, 0.45}) {
    ElevationMap noisy = makeFlatMap(g, 2.0);
    const Box2 region{{-1.0, -1.0}, {0.0, 1.0}};
    drawNoise(noisy, 0.05, cell, region, rng, HeightCombine::kAdd);
    EXPECT_LE((noisy.elevation().array() - 2.0f).abs().maxCoeff(), 0.05f + 1e-6f);
    EXPECT_GT((noisy.elevation().array() - 2.0f).abs().maxCoeff(), 0.01f);
    EXPECT_EQ(noisy.at(0, 0), 2.0f);  // x = -1.45 lies outside the region
  }
}

TEST(TerrainBuilderTest, DiagonalRampRisesAlongItsAxisOnly) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 80;
  g.size_y = 80;
  g.origin = Eigen::Vector2d(-2.0, -2.0);
  ElevationMap map = makeFlatMap(g, 0.0);
  const Eigen::Vector2d from(-1.0, -1.0), to(1.0, 1.0);
  drawRamp(map, from, to, 0.6, 0.1, 0.4, HeightCombine::kMax);
  const Eigen::Vector2d u = (to - from).normalized();
  const Eigen::Vector2d n(-u.y(), u.x());
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix) {
      const Eigen::Vector2d d = g.cellCenter({ix, iy}) - from;
      const double t = d.dot(u) / (to - from).norm();
      const bool inside = t >= 0.0 && t <= 1.0 && std::abs(d.dot(n)) <= 0.3;
      ASSERT_NEAR(map.at(ix, iy), inside ? 0.1 + 0.4 * t : 0.0, 1e-6) << ix << "," << iy;
    }
}

TEST(TerrainBuilderTest, ConeProfileIsExactAtCellCentres) {
  GridGeometry g;
  g.resolution = 0.5;
  g.size_x = 16;
  g.size_y = 16;
  g.origin = Eigen::Vector2d(-4.0, -4.0);
  ElevationMap map = makeFlatMap(g, 0.0);
  drawCone(map, {0.0, 0.0}, 7.0, 3.0, 2.5, HeightCombine::kAdd);
  for (int iy = 0; iy < 16; ++iy)
    for (int ix = 0; ix < 16; ++ix) {
      const double r = g.cellCenter({ix, iy}).norm();
      const double expected = 2.5 * std::clamp((3.5 - r) / 2.0, 0.0, 1.0);
      ASSERT_NEAR(map.at(ix, iy), expected, 1e-6) << ix << "," << iy;
    }
}

}  // namespace
}  // namespace terranav
