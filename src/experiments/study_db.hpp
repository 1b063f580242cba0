#pragma once
// The SQLite database of a study (schema in studies/README.md): one row per finished trial,
// keyed by trial id, with the fingerprint (build id, input hashes, resolved configuration) it
// was computed under; its factor levels in long form; optional trajectories; and the study's
// provenance as key/value rows. Each trial is committed on its own, so a killed run loses at
// most the trials still running. Not thread-safe: one connection, callers serialise.
// Private to the layer.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "terranav/core/pose.hpp"

struct sqlite3;

namespace terranav::study {

/// One finished trial as stored.
struct TrialRow {
  std::string trial_id;
  long long trial_index = 0;
  std::string scenario, family;
  int task = 0;
  long long seed = 0;
  std::string method;
  std::vector<std::pair<std::string, std::string>> levels;
  std::string fingerprint;
  std::string status;
  bool reached = false, safe = false;
  int physically_safe = -1;  ///< 1 / 0 with the Bullet plant, -1 with the kinematic one
  int steps = 0;
  double sim_time_s = 0, path_length_m = 0, final_distance_m = 0;
  std::string first_fault, events;
  double control_mean_ms = 0, wall_time_s = 0;
  std::string build_id;
};

/// An open study database.
class StudyDb {
 public:
  /// Opens or creates `file` with the schema; InputError naming the file on failure.
  explicit StudyDb(const std::string& file);
  ~StudyDb();
  StudyDb(const StudyDb&) = delete;
  StudyDb& operator=(const StudyDb&) = delete;

  const std::string& file() const { return file_; }
  /// A provenance value (study name, spec hash, build id, machine, command, ...).
  void setMeta(const std::string& key, const std::string& value);
  std::optional<std::string> meta(const std::string& key) const;
  std::map<std::string, std::string> allMeta() const;

  /// trial id -> fingerprint of every stored trial.
  std::map<std::string, std::string> fingerprints() const;
  /// Stores (or replaces) one trial with its levels and, when given, its trajectory, in one
  /// transaction.
  void insert(const TrialRow& row, const Path* trajectory);
  /// Removes every trial whose id is not in `keep` (a trial the spec no longer has).
  void pruneTo(const std::set<std::string>& keep);
  /// Every stored trial in trial order, with its levels.
  std::vector<TrialRow> rows() const;

  /// Copies every trial of `other` (a shard) in; a trial present in both must be identical but
  /// for timing, and both must come from the same study file, else InputError.
  void mergeFrom(const std::string& other);

 private:
  void exec(const std::string& sql) const;

  std::string file_;
  sqlite3* db_ = nullptr;
};

}  // namespace terranav::study
