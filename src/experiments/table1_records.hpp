#pragma once
// A finished Table 1 task: its row of tasks.csv and its stored form (the row, the control
// times, the trajectory), plus the statistics the table takes over records. Private to the layer.

#include <optional>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/navigation/path_follower.hpp"

namespace terranav::table1 {

/// One finished task as stored in the result store and written to tasks.csv.
struct TaskRecord {
  std::string map, method;
  int task = 0;
  FollowStatus status = FollowStatus::kTimeout;
  bool safe = false;
  int steps = 0;
  double sim_time_s = 0, path_length_m = 0, final_distance_m = 0;
  int unsafe_poses = 0;
  std::string first_fault;
  int all_collision_steps = 0;
  PlantKind plant = PlantKind::kKinematic;
  /// Kinds of the physical events the Bullet plant (or the Bullet replay) raised, in order of
  /// their first occurrence (empty: none, or the kinematic plant without a replay).
  std::vector<std::string> events;
  /// Kinematic plant with a Bullet replay of a success: whether the replay reached the
  /// trajectory's end (checkTrajectory's tracker); unset without a replay.
  std::optional<bool> replay_reached;
  std::vector<double> control_time_s;
  Path trajectory;
  /// True when the task reached its goal.
  bool reached() const { return status == FollowStatus::kReached; }
  /// True when the run raised an event of this kind ("tipped", "slid", ...).
  bool hadEvent(const std::string& kind) const;
  /// True when the run says anything physical: the Bullet plant, or a Bullet replay.
  bool physicallyJudged() const;
  /// Reached, with no tipped, slid, stuck or left_map event on the way (in the Bullet plant, or
  /// in the Bullet replay, which must also reach the trajectory's end).
  bool physicallySafe() const;
};

/// The header line of tasks.csv.
extern const char* const kCsvHeader;

/// The record's tasks.csv row (no newline).
std::string csvRow(const TaskRecord& r);
/// The stored form: the CSV row, the control times, then one "x y yaw" line per pose.
std::string serialize(const TaskRecord& r);
/// Reads serialize's text back; nullopt when it is malformed (the task then runs again).
std::optional<TaskRecord> deserialize(const std::string& text, const std::string& source);
/// The record of a finished follow run.
TaskRecord makeRecord(const std::string& map, const std::string& method, int task,
                      const FollowResult& f);

/// Value at quantile q by the nearest-rank rule; NaN for no values.
double percentile(std::vector<double> v, double q);
/// Arithmetic mean; NaN for no values.
double mean(const std::vector<double>& v);
/// Fixed-point text with `digits` decimals, "-" for a non-finite value.
std::string fmt(double v, int digits = 2);

}  // namespace terranav::table1
