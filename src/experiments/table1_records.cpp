#include "table1_records.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "terranav/core/error.hpp"

namespace terranav::table1 {

const char* const kCsvHeader =
    "map,method,task,status,reached,safe,steps,sim_time_s,path_length_m,final_distance_m,"
    "unsafe_poses,first_fault,all_collision_steps,plant,physically_safe,events,control_mean_ms,"
    "control_p95_ms";

bool TaskRecord::hadEvent(const std::string& kind) const {
  return std::find(events.begin(), events.end(), kind) != events.end();
}

bool TaskRecord::physicallyJudged() const {
  return plant == PlantKind::kBullet || replay_reached.has_value();
}

bool TaskRecord::physicallySafe() const {
  return physicallyJudged() && reached() && replay_reached.value_or(true) && !hadEvent("tipped") &&
         !hadEvent("slid") && !hadEvent("stuck") && !hadEvent("left_map");
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1;
  return v[std::min(i, v.size() - 1)];
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

std::string csvRow(const TaskRecord& r) {
  std::ostringstream o;
  o << std::setprecision(6) << r.map << ',' << r.method << ',' << r.task << ','
    << toString(r.status) << ',' << (r.reached() ? 1 : 0) << ',' << (r.safe ? 1 : 0) << ','
    << r.steps << ',' << r.sim_time_s << ',' << r.path_length_m << ',' << r.final_distance_m << ','
    << r.unsafe_poses << ',' << (r.first_fault.empty() ? "-" : r.first_fault) << ','
    << r.all_collision_steps << ',' << toString(r.plant) << ','
    << (r.physicallyJudged() ? (r.physicallySafe() ? "1" : "0") : "-") << ',';
  for (std::size_t i = 0; i < r.events.size(); ++i) o << (i ? ";" : "") << r.events[i];
  if (r.events.empty()) o << '-';
  o << ',' << mean(r.control_time_s) * 1e3 << ',' << percentile(r.control_time_s, 0.95) * 1e3;
  return o.str();
}

namespace {

FollowStatus parseStatus(const std::string& s, const std::string& source) {
  for (FollowStatus st : {FollowStatus::kReached, FollowStatus::kTimeout, FollowStatus::kStuck,
                          FollowStatus::kCollision, FollowStatus::kTipped})
    if (s == toString(st)) return st;
  throwInputError(source, "status", "unknown follow status", s);
}

// The fields of a csvRow into `r` (18, or the 15 of rows written before the plant columns,
// which are kinematic); throws on an unreadable number, status or plant.
void parseRow(const std::vector<std::string>& f, const std::string& source, TaskRecord& r) {
  r.map = f[0];
  r.method = f[1];
  r.task = std::stoi(f[2]);
  r.status = parseStatus(f[3], source);
  r.safe = f[5] == "1";
  r.steps = std::stoi(f[6]);
  r.sim_time_s = std::stod(f[7]);
  r.path_length_m = std::stod(f[8]);
  r.final_distance_m = std::stod(f[9]);
  r.unsafe_poses = std::stoi(f[10]);
  r.first_fault = f[11] == "-" ? "" : f[11];
  r.all_collision_steps = std::stoi(f[12]);
  if (f.size() < 18) return;
  r.plant = parsePlantKind(f[13], source, "plant");
  std::stringstream events(f[15]);
  for (std::string kind; std::getline(events, kind, ';');)
    if (kind != "-") r.events.push_back(kind);
  // A kinematic row judged physically comes from a replay; unsafe without a failure event, it
  // did not reach the trajectory's end.
  if (r.plant == PlantKind::kKinematic && f[14] != "-") {
    r.replay_reached = true;
    if (f[14] == "0" && r.reached() && r.physicallySafe()) r.replay_reached = false;
  }
}

}  // namespace

std::string serialize(const TaskRecord& r) {
  std::ostringstream o;
  o << csvRow(r) << '\n' << std::setprecision(9);
  for (double t : r.control_time_s) o << t << ' ';
  o << '\n' << std::setprecision(10);
  for (const Pose2& p : r.trajectory) o << p.x << ' ' << p.y << ' ' << p.yaw << '\n';
  return o.str();
}

std::optional<TaskRecord> deserialize(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string row, times;
  if (!std::getline(in, row) || !std::getline(in, times)) return std::nullopt;
  std::vector<std::string> f;
  std::stringstream rs(row);
  for (std::string cell; std::getline(rs, cell, ',');) f.push_back(cell);
  if (f.size() != 15 && f.size() != 18) return std::nullopt;
  TaskRecord r;
  try {
    parseRow(f, source, r);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::stringstream ts(times);
  for (double t; ts >> t;) r.control_time_s.push_back(t);
  for (Pose2 p; in >> p.x >> p.y >> p.yaw;) r.trajectory.push_back(p);
  if (static_cast<int>(r.trajectory.size()) != r.steps + 1) return std::nullopt;
  return r;
}

TaskRecord makeRecord(const std::string& map, const std::string& method, int task,
                      const FollowResult& f) {
  TaskRecord r;
  r.map = map;
  r.method = method;
  r.task = task;
  r.status = f.status;
  r.safe = f.safe;
  r.steps = f.steps;
  r.sim_time_s = f.sim_time_s;
  r.path_length_m = f.path_length_m;
  r.final_distance_m = f.final_distance_m;
  r.unsafe_poses = f.unsafe_poses;
  r.first_fault = f.first_fault;
  r.all_collision_steps = f.all_collision_steps;
  r.plant = f.plant;
  for (const SimEvent& e : f.events) {
    const std::string kind = toString(e.kind);
    if (!r.hadEvent(kind)) r.events.push_back(kind);
  }
  r.control_time_s = f.control_time_s;
  r.trajectory = f.trajectory;
  return r;
}

}  // namespace terranav::table1
