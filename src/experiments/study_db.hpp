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

/// One step of a trial (with record_trajectories): the pose after it and what produced it.
/// Step 0 is the start: its command, cost, sample count and control time are absent (NULL).
struct StepRow {
  double x = 0.0, y = 0.0, yaw = 0.0;
  bool has_command = false;  ///< false at step 0
  double v = 0.0, w = 0.0;   ///< the command sent, m/s and rad/s
  double min_cost = 0.0;     ///< MPPI's lowest sample cost
  int collision_free = 0;    ///< MPPI samples free of collision
  bool valid = true;         ///< the pose passes the validity predicate
  double goal_distance_m = 0.0;
  double control_ms = 0.0;  ///< wall time of the control computation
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
  /// Stores (or replaces) one trial with its levels and, when given, its steps, in one
  /// transaction.
  void insert(const TrialRow& row, const std::vector<StepRow>* steps);
  /// Removes every trial whose id is not in `keep` (a trial the spec no longer has).
  void pruneTo(const std::set<std::string>& keep);
  /// Every stored trial in trial order, with its levels.
  std::vector<TrialRow> rows() const;
  /// The stored steps of one trial in step order (empty without record_trajectories).
  std::vector<StepRow> steps(const std::string& trial_id) const;

  /// Copies every trial of `other` (a shard) in; a trial present in both must be identical but
  /// for timing, and both must come from the same study file, else InputError.
  void mergeFrom(const std::string& other);

 private:
  void exec(const std::string& sql) const;
  void insertSteps(const std::string& trial_id, const std::vector<StepRow>& steps);

  std::string file_;
  sqlite3* db_ = nullptr;
};

}  // namespace terranav::study
