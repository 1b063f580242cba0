// terranav study end to end on a small study: run, resume, lost trials rerun, shards merged
// equal to the single-process run, the report's files, and preset keys that reach the trials.

#include <cmath>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "../../src/experiments/study_db.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/study.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

const char* const kSpec =
    "name: itest\nseeds: 1\ntasks: 1\nscenarios: [scenarios/pits.yaml]\n"
    "methods:\n  SR+: terranav_sr\n  ST+: terranav_st\n"
    "factors:\n  costs.goal.cost_weight: [30, 5]\n";

StudyOptions options(const fs::path& dir, const std::string& spec_body) {
  fs::create_directories(dir);
  StudyOptions o;
  o.spec_file = (dir / "spec.yaml").string();
  writeFileAtomically(o.spec_file, spec_body);
  o.source_dir = TERRANAV_SOURCE_DIR;
  o.output_dir = (dir / "out").string();
  o.threads = 2;
  return o;
}

// The result columns of every trial, in id order (timing left out).
std::string resultRows(const std::string& db) {
  std::ostringstream o;
  for (const study::TrialRow& r : study::StudyDb(db).rows())
    o << r.trial_id << ' ' << r.trial_index << ' ' << r.fingerprint << ' ' << r.status << ' '
      << r.safe << ' ' << r.steps << ' ' << r.path_length_m << ' ' << r.sim_time_s << '\n';
  return o.str();
}

TEST(Study, RunsResumesAndShardsMergeToTheSameRows) {
  const fs::path dir = fs::temp_directory_path() / "terranav_study_itest";
  fs::remove_all(dir);
  StudyOptions o = options(dir, kSpec);
  std::ostringstream progress;
  const StudySummary first = runStudy(o, progress);
  EXPECT_EQ(first.trials, 4);
  EXPECT_EQ(first.computed, 4);
  EXPECT_NE(progress.str().find("ETA"), std::string::npos);
  for (const char* f : {"report.md", "cells.csv", "comparisons.csv", "trials.csv",
                        "safe_success.png", "interaction_costs.goal.cost_weight.png"})
    EXPECT_TRUE(fs::exists(fs::path(o.output_dir) / f)) << f;
  const std::string report = readFile(first.report_file);
  EXPECT_NE(report.find("McNemar"), std::string::npos);
  EXPECT_NE(report.find("costs.goal.cost_weight"), std::string::npos);
  const std::string single = resultRows(first.db_file);

  // The goal weight reaches the trials: the same task and noise drive differently.
  const std::vector<study::TrialRow> rows = study::StudyDb(first.db_file).rows();
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_NE(rows[0].steps * 1e6 + rows[0].path_length_m,
            rows[1].steps * 1e6 + rows[1].path_length_m);

  // Resume: nothing runs again; a trial lost with a killed run is run, only it.
  EXPECT_EQ(runStudy(o, progress).computed, 0);
  study::StudyDb(first.db_file).pruneTo({rows[0].trial_id, rows[1].trial_id, rows[2].trial_id});
  const StudySummary again = runStudy(o, progress);
  EXPECT_EQ(again.computed, 1);
  EXPECT_EQ(again.resumed, 3);
  EXPECT_EQ(resultRows(first.db_file), single);

  // Two shards, merged, give the single run's rows.
  std::vector<std::string> shards;
  for (int i = 0; i < 2; ++i) {
    StudyOptions s = o;
    s.shard_index = i;
    s.shard_count = 2;
    s.threads = 1;
    const StudySummary part = runStudy(s, progress);
    EXPECT_EQ(part.trials, 2);
    EXPECT_TRUE(part.report_file.empty());
    shards.push_back(part.db_file);
  }
  const std::string merged = (dir / "merged.db").string();
  mergeStudies(merged, shards, progress);
  EXPECT_EQ(resultRows(merged), single);
  fs::remove_all(dir);
}

TEST(Study, RecordsEveryStepWithWhatLedToIt) {
  const fs::path dir = fs::temp_directory_path() / "terranav_study_steps";
  fs::remove_all(dir);
  StudyOptions o = options(dir,
                           "name: steps\nseeds: 1\ntasks: 1\nscenarios: [scenarios/pits.yaml]\n"
                           "methods: {ST+: terranav_st}\nrecord_trajectories: true\n");
  o.threads = 1;
  std::ostringstream progress;
  const StudySummary s = runStudy(o, progress);
  const study::StudyDb db(s.db_file);
  const std::vector<study::TrialRow> rows = db.rows();
  ASSERT_EQ(rows.size(), 1u);
  const std::vector<study::StepRow> steps = db.steps(rows[0].trial_id);
  ASSERT_EQ(static_cast<int>(steps.size()), rows[0].steps + 1);  // the start and every step
  EXPECT_FALSE(steps[0].has_command);
  int invalid = 0;
  double length = 0.0;
  for (std::size_t i = 1; i < steps.size(); ++i) {
    EXPECT_TRUE(steps[i].has_command);
    EXPECT_LE(std::abs(steps[i].v), 0.5 + 1e-9) << i;  // the robot's speed limit
    EXPECT_GT(steps[i].collision_free, 0) << i;
    EXPECT_GE(steps[i].control_ms, 0.0);
    invalid += !steps[i].valid;
    length += std::hypot(steps[i].x - steps[i - 1].x, steps[i].y - steps[i - 1].y);
  }
  EXPECT_EQ(rows[0].safe, rows[0].reached && invalid == 0 && steps[0].valid);
  EXPECT_NEAR(length, rows[0].path_length_m, 1e-6);
  EXPECT_NEAR(steps.back().goal_distance_m, rows[0].final_distance_m, 1e-9);
  fs::remove_all(dir);
}

TEST(Study, APresetKeyThatDoesNotExistNamesTheStudyAndKey) {
  const fs::path dir = fs::temp_directory_path() / "terranav_study_badkey";
  fs::remove_all(dir);
  StudyOptions o = options(dir,
                           "name: bad\ntasks: 1\nscenarios: [scenarios/pits.yaml]\n"
                           "methods:\n  SR+: {preset: terranav_sr, set: {costs.slopes.enabled: "
                           "true}}\n");
  std::ostringstream progress;
  try {
    runStudy(o, progress);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("spec.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("slopes"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terranav
