// Study files: parsing, expansion into trials with stable ids, sampled levels, bad input; the
// database: insert, resume keys, pruning and merging.

#include <filesystem>
#include <set>

#include <gtest/gtest.h>

#include "../../src/experiments/study_db.hpp"
#include "../../src/experiments/study_spec.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"

namespace terranav::study {
namespace {

namespace fs = std::filesystem;

std::string writeSpec(const std::string& name, const std::string& body) {
  const fs::path dir = fs::temp_directory_path() / "terranav_study_spec";
  fs::create_directories(dir);
  const std::string file = (dir / (name + ".yaml")).string();
  writeFileAtomically(file, body);
  return file;
}

const char* const kBase =
    "name: t\nseeds: 3\ntasks: 2\nscenarios: [scenarios/pits.yaml]\n"
    "methods:\n  SR+: terranav_sr\n";

std::vector<Trial> trialsOf(const std::string& file) {
  const Spec spec = loadSpec(file);
  const auto scenarios = loadScenarios(spec, TERRANAV_SOURCE_DIR, "",
                                       (fs::temp_directory_path() / "terranav_study_gen").string());
  return expandTrials(spec, scenarios);
}

TEST(StudySpec, ExpandsTheGridInOrderWithIdsThatSurviveAddedMethods) {
  const std::string grid = std::string(kBase) +
                           "factors:\n  reference: [line, global]\n"
                           "  costs.slope.cost_weight: [5, 10, 20]\n";
  const std::vector<Trial> a = trialsOf(writeSpec("grid", grid));
  ASSERT_EQ(a.size(), 2u * 3u * 1u * 6u);  // tasks x seeds x methods x levels
  EXPECT_EQ(a[0].level("reference", ""), "line");
  EXPECT_EQ(a[0].level("costs.slope.cost_weight", ""), "5");
  EXPECT_EQ(a[1].level("costs.slope.cost_weight", ""), "10");  // the last factor varies fastest
  EXPECT_EQ(a[3].level("reference", ""), "global");
  std::set<std::string> ids;
  for (const Trial& t : a) ids.insert(t.id);
  EXPECT_EQ(ids.size(), a.size());
  // Another method changes the indices, not the ids of the trials that were there.
  const std::string more =
      std::string(kBase) + "  ST+: terranav_st\n" + grid.substr(std::string(kBase).size());
  const std::vector<Trial> b = trialsOf(writeSpec("grid2", more));
  ASSERT_EQ(b.size(), 2 * a.size());
  std::set<std::string> ids_b;
  for (const Trial& t : b) ids_b.insert(t.id);
  for (const std::string& id : ids) EXPECT_TRUE(ids_b.count(id)) << id;
}

TEST(StudySpec, LatinHypercubeDrawsOneValuePerStratum) {
  const std::string body = std::string(kBase) +
                           "sample: {method: latin_hypercube, count: 10, seed: 4, ranges: "
                           "{mppi.temperature: [0.1, 1.1]}}\n";
  const Spec spec = loadSpec(writeSpec("lhs", body));
  const auto combos = levelCombinations(spec);
  ASSERT_EQ(combos.size(), 10u);
  std::set<int> strata;
  for (const auto& c : combos) {
    ASSERT_EQ(c.size(), 2u);  // sample index, value
    const double v = std::stod(c[1].second);
    EXPECT_GE(v, 0.1);
    EXPECT_LE(v, 1.1);
    strata.insert(static_cast<int>((v - 0.1) * 10));
  }
  EXPECT_EQ(strata.size(), 10u);
  EXPECT_EQ(levelCombinations(loadSpec(writeSpec("lhs", body))), combos);  // seeded
}

// The error a study file gives, or "no error".
std::string error(const std::string& name, const std::string& body) {
  try {
    loadSpec(writeSpec(name, body));
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

TEST(StudySpec, BadFilesNameTheKeyAndValue) {
  EXPECT_NE(error("b1", std::string(kBase) + "factors: {reference: [line, curvy]}\n").find("curvy"),
            std::string::npos);
  EXPECT_NE(error("b2", std::string(kBase) + "factors: {speed: [1, 2]}\n").find("speed"),
            std::string::npos);
  EXPECT_NE(error("b3", std::string(kBase) + "seeds: 0\n").find("seeds"), std::string::npos);
  EXPECT_NE(error("b4", "name: t\nscenarios: [a.yaml]\n").find("methods"), std::string::npos);
  EXPECT_NE(
      error("b5", std::string(kBase) + "factors: {reference: [line, line]}\n").find("distinct"),
      std::string::npos);
  EXPECT_NE(error("b6", std::string(kBase) + "colour: red\n").find("colour"), std::string::npos);
}

TEST(StudySpec, WorldFactorsGenerateAMapPerLevel) {
  const std::string sources =
      "name: w\nseeds: 1\ntasks: 2\nscenarios:\n  - scenarios/pits.yaml\n"
      "  - {generate: ramp, variants: 2, tasks: 3, seed: 4}\n"
      "  - {generate: cone, variants: 1, tasks: 2, seed: 4, set: {height_m: 1.0}}\n"
      "methods:\n  SR+: terranav_sr\n";
  const std::string body = sources + "factors:\n  world.width_m: [2.0, 4.0]\n";
  const Spec spec = loadSpec(writeSpec("world", body));
  const auto scenarios = loadScenarios(spec, TERRANAV_SOURCE_DIR, "",
                                       (fs::temp_directory_path() / "terranav_study_gen").string());
  // pits; ramp at width 2 and 4, two maps each; one cone.
  ASSERT_EQ(scenarios.size(), 6u);
  EXPECT_EQ(scenarios[1].label, "ramp_4_0_width_m=2.0");
  EXPECT_EQ(scenarios[3].label, "ramp_4_0_width_m=4.0");
  EXPECT_EQ(scenarios[5].label, "cone_4_0_height_m=1");
  EXPECT_NE(scenarios[1].content_hash, scenarios[3].content_hash);
  const std::vector<Trial> trials = expandTrials(spec, scenarios);
  ASSERT_EQ(trials.size(), 2u + 4u * 2u + 2u);
  EXPECT_TRUE(trials[0].levels.empty());  // a file scenario has no world levels
  EXPECT_EQ(trials[2].level("world.width_m", ""), "2.0");
  EXPECT_EQ(trials.back().level("world.height_m", ""), "1");
  // The pits trials keep their ids without the world factor.
  const std::vector<Trial> plain = trialsOf(writeSpec("world_plain", sources));
  EXPECT_EQ(plain[0].id, trials[0].id);
  EXPECT_EQ(plain[1].id, trials[1].id);
}

TEST(StudySpec, BadWorldSettingsNameTheKeyAndValue) {
  const std::string ramp =
      "name: t\nseeds: 1\nscenarios:\n  - {generate: ramp, variants: 1, tasks: 2}\n"
      "methods:\n  SR+: terranav_sr\n";
  EXPECT_NE(error("w1", ramp + "factors: {world.wdth_m: [2]}\n").find("no generated scenario"),
            std::string::npos);
  EXPECT_NE(error("w2", ramp + "factors: {world.width_m: [wide]}\n").find("must be a number"),
            std::string::npos);
  EXPECT_NE(error("w3", ramp + "factors: {world.width_m: [100]}\n").find("set.width_m"),
            std::string::npos);
  const std::string fixed =
      "name: t\nseeds: 1\nscenarios:\n  - {generate: ramp, variants: 1, tasks: 2, "
      "set: {width_m: 3}}\nmethods:\n  SR+: terranav_sr\n";
  EXPECT_NE(error("w4", fixed + "factors: {world.width_m: [2]}\n").find("fixes it already"),
            std::string::npos);
  EXPECT_EQ(error("w5", fixed), "no error");
}

TrialRow row(const std::string& id, long long index, int steps) {
  TrialRow r;
  r.trial_id = id;
  r.trial_index = index;
  r.scenario = r.family = "pits";
  r.method = "SR+";
  r.levels = {{"reference", "line"}};
  r.fingerprint = "fp";
  r.status = "reached";
  r.reached = r.safe = true;
  r.steps = steps;
  r.path_length_m = 11.5;
  r.wall_time_s = 0.1 * steps;
  return r;
}

TEST(StudyDb, StoresPrunesAndMergesShards) {
  const fs::path dir = fs::temp_directory_path() / "terranav_study_db";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string a = (dir / "a.db").string(), b = (dir / "b.db").string();
  {
    StudyDb da(a), db(b);
    for (StudyDb* d : {&da, &db}) d->setMeta("study", "t"), d->setMeta("spec_hash", "h");
    StepRow start, moved;
    moved.x = 1.0;
    moved.has_command = true;
    moved.v = 0.4;
    moved.collision_free = 12;
    moved.valid = false;
    const std::vector<StepRow> steps = {start, moved};
    da.insert(row("x", 0, 10), &steps);
    const std::vector<StepRow> back = da.steps("x");
    ASSERT_EQ(back.size(), 2u);
    EXPECT_FALSE(back[0].has_command);  // NULL command at the start
    EXPECT_TRUE(back[0].valid);
    EXPECT_EQ(back[1].x, 1.0);
    EXPECT_EQ(back[1].v, 0.4);
    EXPECT_EQ(back[1].collision_free, 12);
    EXPECT_FALSE(back[1].valid);
    da.insert(row("y", 1, 20), nullptr);
    db.insert(row("z", 2, 30), nullptr);
    db.insert(row("y", 1, 20), nullptr);  // in both shards, identical
    EXPECT_EQ(da.fingerprints().at("x"), "fp");
    ASSERT_EQ(da.rows().size(), 2u);
    EXPECT_EQ(da.rows()[0].levels, row("x", 0, 10).levels);
  }
  const std::string merged = (dir / "m.db").string();
  {
    StudyDb m(merged);
    m.mergeFrom(a);
    m.mergeFrom(b);
    const std::vector<TrialRow> rows = m.rows();
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[2].trial_id, "z");
    EXPECT_EQ(*m.meta("study"), "t");
    m.pruneTo({"x", "z"});
    EXPECT_EQ(m.rows().size(), 2u);
  }
  {
    // A shard whose copy of a trial differs, or from another study, is refused.
    StudyDb c((dir / "c.db").string());
    c.setMeta("study", "t");
    c.setMeta("spec_hash", "h");
    c.insert(row("x", 0, 11), nullptr);
    StudyDb m(merged);
    EXPECT_THROW(m.mergeFrom((dir / "c.db").string()), InputError);
    StudyDb other((dir / "o.db").string());
    other.setMeta("study", "u");
    other.setMeta("spec_hash", "h");
    EXPECT_THROW(m.mergeFrom((dir / "o.db").string()), InputError);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terranav::study
