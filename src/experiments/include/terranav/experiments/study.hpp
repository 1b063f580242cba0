#pragma once
// Cost-function studies (`terranav study`): a study file (studies/README.md) names scenarios
// (files or generated Table 1 variants), methods (controller presets with changed keys),
// factors with levels (any preset key, the reference, the planner, the plant, the robot) and
// seeds; it expands into a deterministic list of trials with stable ids. Trials run on a thread
// pool (with --shard only one deterministic slice) into an SQLite database, one commit per
// trial, each keyed by its id and fingerprint (build id, input hashes, resolved preset), so a
// killed run resumes with nothing lost and nothing run twice. The report gives per-cell rates
// with Wilson intervals and means with bootstrap intervals, paired comparisons of the methods
// on the same tasks and seeds (McNemar, paired bootstrap), an effect table per factor, and bar
// charts with the intervals.

#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What `terranav study SPEC` does.
struct StudyOptions {
  std::string spec_file;
  std::string source_dir;        ///< repository root: scenarios/, presets, relative scenario files
  std::string authors_data_dir;  ///< for scenarios on the authors' maps
  std::string output_dir;        ///< empty: results/studies/<study name> under the working dir
  std::string db_file;           ///< empty: <output>/study.db, or <output>/shard_<i>_of_<n>.db
  int threads = 0;               ///< 0 = hardware concurrency
  int shard_index = 0, shard_count = 1;
  bool resume = true;
  bool report = true;  ///< write the report after an unsharded run
  RunInfo run_info;

  void validate() const;
};

/// What a run did.
struct StudySummary {
  int trials = 0, computed = 0, resumed = 0, pruned = 0;
  std::string db_file, report_file;
};

/// Prints the trial list (index, id, scenario, task, seed, method, levels) of the spec.
void listStudy(const StudyOptions& options, std::ostream& out);

/// Runs (or resumes) the spec's trials of this shard into the database; reports when unsharded.
StudySummary runStudy(const StudyOptions& options, std::ostream& progress);

/// Joins shard databases of one study into `out_db` (created when missing).
void mergeStudies(const std::string& out_db, const std::vector<std::string>& inputs,
                  std::ostream& progress);

/// Writes report.md, cells.csv, trials.csv and the figures of a study database into `dir`
/// (empty: the database's folder); returns the path of report.md.
std::string reportStudy(const std::string& db_file, const std::string& dir, const RunInfo& info,
                        std::ostream& progress);

}  // namespace terranav
