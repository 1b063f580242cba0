#include "terranav/navigation/table1.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace {

/// A map of the table: where it comes from and the paper column it reproduces.
struct MapSpec {
  const char* id;
  const char* label;
  int authors_index;     ///< 1..3 for the authors' maps, 0 for procedural ones
  const char* scenario;  ///< scenario file under scenarios/
};

const MapSpec kMaps[] = {
    {"authors_1", "authors' map 1 (cone)", 1, "authors_map_1.yaml"},
    {"authors_2", "authors' map 2 (ramp)", 2, "authors_map_2.yaml"},
    {"authors_3", "authors' map 3 (pits)", 3, "authors_map_3.yaml"},
    {"cone", "procedural cone", 0, "cone.yaml"},
    {"ramp", "procedural ramp", 0, "ramp.yaml"},   {"pits", "procedural pits", 0, "pits.yaml"}};

/// A method: controller preset, the authors' results-file tag and the figure colour.
struct MethodSpec {
  const char* id;
  const char* preset;
  const char* authors_tag;  ///< "sr" / "trav" for the authors' methods, "" for ours
  viz::Rgba colour;
};

const MethodSpec kMethods[] = {{"SR", "authors_sr.yaml", "sr", {0.85, 0.1, 0.1, 0.55}},
                               {"ST", "authors_st.yaml", "trav", {0.05, 0.6, 0.1, 0.55}},
                               {"SR+", "terranav_sr.yaml", "", {1.0, 0.55, 0.0, 0.55}},
                               {"ST+", "terranav_st.yaml", "", {0.1, 0.3, 0.9, 0.55}}};

/// The paper's Table 1 (tasks solved by both methods): success %, path length m, sim time s.
struct PaperCell {
  double success_pct, length_m, time_s;
};
std::optional<PaperCell> paperTable1(int authors_index, const std::string& method) {
  // Columns: Map 1 ST, SR; Map 2 ST, SR; Map 3 ST, SR.
  static const PaperCell st[] = {{100, 11.36, 30.51}, {100, 11.02, 28.52}, {98, 10.92, 28.38}};
  static const PaperCell sr[] = {{100, 11.18, 29.98}, {100, 10.99, 28.05}, {98, 11.26, 31.49}};
  if (authors_index < 1 || authors_index > 3) return std::nullopt;
  if (method == "ST") return st[authors_index - 1];
  if (method == "SR") return sr[authors_index - 1];
  return std::nullopt;
}

/// One finished task as stored in .runs/ and tasks.csv.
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
  std::vector<double> control_time_s;
  Path trajectory;
  bool reached() const { return status == FollowStatus::kReached; }
};

const char* kCsvHeader =
    "map,method,task,status,reached,safe,steps,sim_time_s,path_length_m,final_distance_m,"
    "unsafe_poses,first_fault,all_collision_steps,control_mean_ms,control_p95_ms";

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

std::string csvRow(const TaskRecord& r) {
  std::ostringstream o;
  o << std::setprecision(6) << r.map << ',' << r.method << ',' << r.task << ','
    << toString(r.status) << ',' << (r.reached() ? 1 : 0) << ',' << (r.safe ? 1 : 0) << ','
    << r.steps << ',' << r.sim_time_s << ',' << r.path_length_m << ',' << r.final_distance_m << ','
    << r.unsafe_poses << ',' << (r.first_fault.empty() ? "-" : r.first_fault) << ','
    << r.all_collision_steps << ',' << mean(r.control_time_s) * 1e3 << ','
    << percentile(r.control_time_s, 0.95) * 1e3;
  return o.str();
}

FollowStatus parseStatus(const std::string& s, const std::string& file) {
  for (FollowStatus st : {FollowStatus::kReached, FollowStatus::kTimeout, FollowStatus::kStuck,
                          FollowStatus::kCollision})
    if (s == toString(st)) return st;
  throwInputError(file, "status", "unknown follow status", s);
}

/// Per-task file: the CSV row, the control times, then one "x y yaw" line per pose.
std::string serialize(const TaskRecord& r) {
  std::ostringstream o;
  o << csvRow(r) << '\n' << std::setprecision(9);
  for (double t : r.control_time_s) o << t << ' ';
  o << '\n' << std::setprecision(10);
  for (const Pose2& p : r.trajectory) o << p.x << ' ' << p.y << ' ' << p.yaw << '\n';
  return o.str();
}

std::optional<TaskRecord> deserialize(const std::string& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::string row, times;
  if (!std::getline(in, row) || !std::getline(in, times)) return std::nullopt;
  std::vector<std::string> f;
  std::stringstream rs(row);
  for (std::string cell; std::getline(rs, cell, ',');) f.push_back(cell);
  if (f.size() != 15) return std::nullopt;
  TaskRecord r;
  try {
    r.map = f[0];
    r.method = f[1];
    r.task = std::stoi(f[2]);
    r.status = parseStatus(f[3], file);
    r.safe = f[5] == "1";
    r.steps = std::stoi(f[6]);
    r.sim_time_s = std::stod(f[7]);
    r.path_length_m = std::stod(f[8]);
    r.final_distance_m = std::stod(f[9]);
    r.unsafe_poses = std::stoi(f[10]);
    r.first_fault = f[11] == "-" ? "" : f[11];
    r.all_collision_steps = std::stoi(f[12]);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::stringstream ts(times);
  for (double t; ts >> t;) r.control_time_s.push_back(t);
  for (Pose2 p; in >> p.x >> p.y >> p.yaw;) r.trajectory.push_back(p);
  if (static_cast<int>(r.trajectory.size()) != r.steps + 1) return std::nullopt;
  return r;
}

/// A loaded map with everything its tasks share (immutable during the run).
struct MapContext {
  const MapSpec* spec = nullptr;
  ElevationMap map;
  std::vector<NavTask> tasks;
  RobotParams robot;                     ///< the scenario's robot
  std::unique_ptr<TerrainModel> safety;  ///< the robot with the paper's analysis and limits
};

/// A (map, method) pair: the preset applied to the map's robot, its terrain and cost model.
struct PairContext {
  const MapContext* map = nullptr;
  const MethodSpec* method = nullptr;
  ControllerPreset preset;
  ControllerSetup setup;
  std::unique_ptr<TerrainModel> terrain;
  std::unique_ptr<TrajectoryCost> cost;
};

std::string fmt(double v, int digits = 2) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

const MapSpec& findMap(const std::string& id) {
  for (const MapSpec& m : kMaps)
    if (id == m.id) return m;
  std::string valid;
  for (const MapSpec& m : kMaps) valid += std::string(valid.empty() ? "" : ", ") + m.id;
  throwInputError("bench table1", "--maps", "unknown map id (valid: " + valid + ")", id);
}

const MethodSpec& findMethod(const std::string& id) {
  for (const MethodSpec& m : kMethods)
    if (id == m.id) return m;
  std::string valid;
  for (const MethodSpec& m : kMethods) valid += std::string(valid.empty() ? "" : ", ") + m.id;
  throwInputError("bench table1", "--methods", "unknown method id (valid: " + valid + ")", id);
}

/// The authors' figures for one map and method from their per-task results files.
struct AuthorsFigures {
  int solved = 0, total = 0;
  double length_own = NAN, time_own = NAN, length_both = NAN, time_both = NAN, control_ms = NAN;
};

std::optional<AuthorsFigures> authorsFigures(const std::string& dir, int map_index,
                                             const std::string& tag, const std::string& other_tag,
                                             int tasks) {
  if (dir.empty() || map_index == 0 || tag.empty()) return std::nullopt;
  const auto file = [&](const std::string& t, int k) {
    return dir + "/results/map_" + std::to_string(map_index) + "_" + t + "_result_task_" +
           std::to_string(k) + ".txt";
  };
  if (!fs::exists(file(tag, 0))) return std::nullopt;
  AuthorsFigures f;
  std::vector<double> lo, to, lb, tb, c;
  for (int k = 0; k < tasks; ++k) {
    if (!fs::exists(file(tag, k))) break;
    const AuthorsTaskResult r = readAuthorsTaskResult(file(tag, k));
    ++f.total;
    c.push_back(r.control_time_s * 1e3);
    if (!r.reached) continue;
    ++f.solved;
    lo.push_back(r.path_length_m);
    to.push_back(r.steps * 0.1);
    const bool other =
        fs::exists(file(other_tag, k)) && readAuthorsTaskResult(file(other_tag, k)).reached;
    if (other) {
      lb.push_back(r.path_length_m);
      tb.push_back(r.steps * 0.1);
    }
  }
  f.length_own = mean(lo);
  f.time_own = mean(to);
  f.length_both = mean(lb);
  f.time_both = mean(tb);
  f.control_ms = mean(c);
  return f;
}

void writeFigure(const MapContext& mc, const std::vector<const TaskRecord*>& records,
                 const std::vector<std::string>& methods, const std::string& path) {
  viz::LayerFigureSpec spec;
  spec.title = std::string(mc.spec->label) + ": trajectories";
  spec.colour_bar_label = "elevation [m]";
  spec.width_px = 1000;
  viz::Figure figure = viz::elevationFigure(mc.map, spec);
  figure.drawMask(mc.safety->layers().traversable, 0, viz::Rgba{0.35, 0.0, 0.45, 0.35});
  figure.addLegendEntry("untraversable (Sock)", viz::Rgba{0.35, 0.0, 0.45, 0.35});
  for (const std::string& id : methods) {
    const MethodSpec& m = findMethod(id);
    viz::LineStyle style;
    style.colour = m.colour;
    style.width_px = 1.2;
    viz::LineStyle failed = style;
    failed.dashed = true;
    failed.width_px = 2.0;
    for (const TaskRecord* r : records)
      if (r->method == id) figure.drawPath(r->trajectory, r->reached() ? style : failed);
    style.colour.a = 1.0;
    figure.addLegendEntry(id + " (dashed: failed)", style);
  }
  std::vector<NavTask> tasks;
  std::set<int> ids;
  for (const TaskRecord* r : records) ids.insert(r->task);
  for (const NavTask& t : mc.tasks)
    if (ids.count(t.id)) tasks.push_back(t);
  viz::drawTasks(figure, tasks);
  figure.writePng(path);
}

}  // namespace

void Table1Options::validate() const {
  TERRANAV_REQUIRE(tasks >= 0, "bench table1", "--tasks", "must be zero (all) or positive",
                   toText(tasks));
  TERRANAV_REQUIRE(threads >= 0, "bench table1", "--threads",
                   "must be zero (all cores) or positive", toText(threads));
  TERRANAV_REQUIRE(!output_dir.empty(), "bench table1", "--output", "must not be empty", "");
  follow.validate("bench table1");
  for (const std::string& m : maps) findMap(m);
  for (const std::string& m : methods) findMethod(m);
}

std::vector<std::string> table1MapIds() {
  std::vector<std::string> ids;
  for (const MapSpec& m : kMaps) ids.emplace_back(m.id);
  return ids;
}

std::vector<std::string> table1MethodIds() {
  std::vector<std::string> ids;
  for (const MethodSpec& m : kMethods) ids.emplace_back(m.id);
  return ids;
}

AuthorsTaskResult readAuthorsTaskResult(const std::string& path) {
  std::ifstream in(path);
  TERRANAV_REQUIRE(static_cast<bool>(in), path, "file", "cannot be read", path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos) lines.push_back(line.substr(first));
  }
  TERRANAV_REQUIRE(lines.size() >= 3, path, "lines", "expected poses, True/False, a time",
                   toText(lines.size()));
  AuthorsTaskResult r;
  const std::string& flag = lines[lines.size() - 2];
  TERRANAV_REQUIRE(flag.rfind("True", 0) == 0 || flag.rfind("False", 0) == 0, path,
                   "line " + toText(lines.size() - 1), "expected True or False", flag);
  r.reached = flag.rfind("True", 0) == 0;
  try {
    r.control_time_s = std::stod(lines.back());
  } catch (const std::exception&) {
    throwInputError(path, "line " + toText(lines.size()), "expected a time in seconds",
                    lines.back());
  }
  double px = 0, py = 0;
  for (std::size_t i = 0; i + 2 < lines.size(); ++i) {
    std::istringstream s(lines[i]);
    double x, y, yaw;
    TERRANAV_REQUIRE(static_cast<bool>(s >> x >> y >> yaw), path, "line " + toText(i + 1),
                     "expected x y yaw", lines[i]);
    if (i > 0) r.path_length_m += std::hypot(x - px, y - py);
    px = x;
    py = y;
    ++r.steps;
  }
  return r;
}

Table1Summary runTable1(const Table1Options& options, std::ostream& progress) {
  options.validate();
  const std::string scenarios = options.source_dir + "/scenarios";
  const bool have_authors =
      !options.authors_data_dir.empty() && fs::exists(options.authors_data_dir + "/data/map_1.xml");

  // Maps: the requested ones, or every available one (the authors' only with their folder).
  std::vector<std::string> map_ids = options.maps;
  if (map_ids.empty()) {
    for (const MapSpec& m : kMaps)
      if (m.authors_index == 0 || have_authors) map_ids.emplace_back(m.id);
  }
  std::vector<std::string> method_ids = options.methods;
  if (method_ids.empty()) {
    for (const MethodSpec& m : kMethods)
      if (fs::exists(scenarios + "/controllers/" + m.preset)) method_ids.emplace_back(m.id);
  }

  std::vector<std::unique_ptr<MapContext>> maps;
  for (const std::string& id : map_ids) {
    auto mc = std::make_unique<MapContext>();
    mc->spec = &findMap(id);
    if (mc->spec->authors_index > 0)
      TERRANAV_REQUIRE(have_authors, "bench table1", "--authors-data",
                       "map " + id + " needs the authors' folder (with data/map_1.xml)",
                       options.authors_data_dir);
    ScenarioContext context;
    context.authors_data_dir = options.authors_data_dir;
    Scenario s = loadScenario(scenarios + "/" + mc->spec->scenario, context);
    mc->map = std::move(s.map);
    mc->tasks = std::move(s.tasks);
    mc->robot = s.robot;
    if (options.tasks > 0 && static_cast<int>(mc->tasks.size()) > options.tasks)
      mc->tasks.resize(static_cast<std::size_t>(options.tasks));
    // Safety is judged by one fixed predicate (the robot's limits, the paper's analysis),
    // whatever the method.
    TerrainSetup safety;
    safety.robot = mc->robot;
    mc->safety = std::make_unique<TerrainModel>(mc->map, safety);
    maps.push_back(std::move(mc));
  }
  std::vector<std::unique_ptr<PairContext>> pairs;
  for (const auto& mc : maps) {
    for (const std::string& id : method_ids) {
      auto pc = std::make_unique<PairContext>();
      pc->map = mc.get();
      pc->method = &findMethod(id);
      pc->preset = loadControllerPreset(scenarios + "/controllers/" + pc->method->preset);
      pc->setup = resolveController(pc->preset, mc->robot);
      pc->terrain = std::make_unique<TerrainModel>(mc->map, pc->setup.terrain);
      pc->cost = std::make_unique<TrajectoryCost>(pc->terrain->costModel());
      pairs.push_back(std::move(pc));
    }
  }

  // A finished task is reused only for the same preset, protocol, seed and map size.
  const auto fingerprint = [&](const PairContext& pc) {
    std::ostringstream key;
    key << std::setprecision(17) << toYaml(pc.preset, pc.setup) << options.seed << ' ' << options.follow.dt
        << ' ' << options.follow.max_steps << ' ' << options.follow.goal_tolerance_m << ' '
        << options.follow.stuck_window_steps << ' ' << options.follow.stuck_min_progress_m << ' '
        << options.follow.blocked_steps_to_abort << ' ' << pc.map->map.geometry().size_x << ' '
        << pc.map->map.geometry().size_y;
    std::ostringstream hex;
    hex << std::hex << (hashText(key.str()) & 0xffffffffULL);
    return hex.str();
  };
  // Jobs in a fixed order (map, method, task): results are stored by index.
  struct Job {
    const PairContext* pair;
    const NavTask* task;
    std::string file;
  };
  std::vector<Job> jobs;
  const std::string runs_dir = options.output_dir + "/.runs";
  fs::create_directories(runs_dir);
  for (const auto& pc : pairs)
    for (const NavTask& t : pc->map->tasks)
      jobs.push_back({pc.get(), &t,
                      runs_dir + "/" + pc->map->spec->id + "_" + pc->method->id + "_" +
                          std::to_string(t.id) + "_" + fingerprint(*pc) + ".txt"});
  std::vector<std::optional<TaskRecord>> records(jobs.size());
  Table1Summary summary;
  summary.runs = static_cast<int>(jobs.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (options.resume) records[i] = deserialize(jobs[i].file);
    if (records[i])
      ++summary.resumed;
    else
      pending.push_back(i);
  }
  const int threads = std::max(
      1, std::min<int>(options.threads > 0 ? options.threads
                                           : static_cast<int>(std::thread::hardware_concurrency()),
                       static_cast<int>(std::max<std::size_t>(1, pending.size()))));
  progress << "table1: " << jobs.size() << " runs (" << summary.resumed << " resumed, "
           << pending.size() << " to do) on " << threads << " thread(s)\n"
           << std::flush;

  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::size_t done = 0;
  std::string first_error;
  const auto start = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (;;) {
      const std::size_t n = next.fetch_add(1);
      if (n >= pending.size()) return;
      const Job& job = jobs[pending[n]];
      TaskRecord r;
      try {
        MppiParams params = job.pair->setup.mppi;
        params.seed = deriveSeed(
            options.seed, hashText(std::string(job.pair->map->spec->id) + "/" +
                                   job.pair->method->id + "/" + std::to_string(job.task->id)));
        MppiController controller(*job.pair->cost, params);
        const FollowResult f =
            followTask(controller, job.pair->map->safety->validity(), *job.task, options.follow);
        r.map = job.pair->map->spec->id;
        r.method = job.pair->method->id;
        r.task = job.task->id;
        r.status = f.status;
        r.safe = f.safe;
        r.steps = f.steps;
        r.sim_time_s = f.sim_time_s;
        r.path_length_m = f.path_length_m;
        r.final_distance_m = f.final_distance_m;
        r.unsafe_poses = f.unsafe_poses;
        r.first_fault = f.first_fault;
        r.all_collision_steps = f.all_collision_steps;
        r.control_time_s = f.control_time_s;
        r.trajectory = f.trajectory;
        writeFileAtomically(job.file, serialize(r));
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex);
        if (first_error.empty()) first_error = e.what();
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex);
      records[pending[n]] = std::move(r);
      ++done;
      if (done == pending.size() || done % std::max<std::size_t>(1, pending.size() / 20) == 0) {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        progress << "table1: " << done << "/" << pending.size() << " done, " << fmt(s, 1) << " s\n"
                 << std::flush;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!first_error.empty()) throw InputError(first_error);
  summary.computed = static_cast<int>(done);

  // Per-task CSV, ordered by (map, method, task).
  std::ostringstream csv;
  csv << kCsvHeader << '\n';
  for (const auto& r : records) csv << csvRow(*r) << '\n';
  writeFileAtomically(options.output_dir + "/tasks.csv", csv.str());
  // The resolved configuration of every method.
  for (const auto& pc : pairs)
    if (pc->map == maps.front().get())
      writeFileAtomically(options.output_dir + "/config/" + pc->method->id + ".yaml",
                          "# resolved from scenarios/controllers/" +
                              std::string(pc->method->preset) + "\n" + toYaml(pc->preset, pc->setup));

  // The table.
  std::ostringstream md;
  md << "# Table 1: MPPI path following with the paper's terrain cost functions\n\n"
     << options.run_info.markdown() << "\n"
     << "Protocol (the authors' runner): kinematic unicycle at dt " << options.follow.dt
     << " s, reference = straight line from the current pose to the goal rebuilt every step, "
     << "success = within " << options.follow.goal_tolerance_m << " m of the goal in at most "
     << options.follow.max_steps << " steps. Safe success additionally requires every executed "
     << "pose to pass the shared pose-validity predicate (footprint cells known and Sock-"
     << "traversable, plane-fit slope <= 0.2 rad and roughness <= 0.01 m, static tip-over "
     << "margin, chassis clear of the terrain). Methods: SR / ST = the authors' parameter sets "
     << "unchanged (scenarios/controllers/authors_*.yaml); SR+ / ST+ = tuned presets "
     << "(scenarios/controllers/terranav_*.yaml). Seed " << options.seed << ".\n\n"
     << "Columns: *both* = mean over the tasks of that map solved by every method in this "
     << "table (the paper's rule); *own* = over the method's own successes; failures = timeout "
     << "/ stuck (no 0.1 m progress in 20 s) / collision (every sample in collision for "
     << options.follow.blocked_steps_to_abort << " steps); control time = wall time of one "
     << "control computation on this machine (mean and 95th percentile over all steps). "
     << "Paper = its Table 1; authors' files = recomputed from their per-task results.\n\n";
  md << "| map | method | success | safe success | failures t/s/c | length both, m | time both, "
        "s | length own, m | time own, s | control mean, ms | control p95, ms | paper: success "
        "/ length / time | authors' files: success / length own / time own / control ms |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& mc : maps) {
    std::vector<const TaskRecord*> of_map;
    for (const auto& r : records)
      if (r->map == mc->spec->id) of_map.push_back(&*r);
    std::set<int> both;
    for (const NavTask& t : mc->tasks) both.insert(t.id);
    for (const TaskRecord* r : of_map)
      if (!r->reached()) both.erase(r->task);
    for (const std::string& id : method_ids) {
      int n = 0, ok = 0, safe = 0, timeout = 0, stuck = 0, collision = 0;
      std::vector<double> lb, tb, lo, to, ct;
      for (const TaskRecord* r : of_map) {
        if (r->method != id) continue;
        ++n;
        ct.insert(ct.end(), r->control_time_s.begin(), r->control_time_s.end());
        if (r->status == FollowStatus::kTimeout) ++timeout;
        if (r->status == FollowStatus::kStuck) ++stuck;
        if (r->status == FollowStatus::kCollision) ++collision;
        if (!r->reached()) continue;
        ++ok;
        if (r->safe) ++safe;
        lo.push_back(r->path_length_m);
        to.push_back(r->sim_time_s);
        if (both.count(r->task)) {
          lb.push_back(r->path_length_m);
          tb.push_back(r->sim_time_s);
        }
      }
      const MethodSpec& m = findMethod(id);
      std::string paper = "-", authors = "-";
      if (const auto p = paperTable1(mc->spec->authors_index, id))
        paper = fmt(p->success_pct, 0) + "% / " + fmt(p->length_m) + " / " + fmt(p->time_s);
      const std::string other = std::string(m.authors_tag) == "sr" ? "trav" : "sr";
      if (const auto a = authorsFigures(options.authors_data_dir, mc->spec->authors_index,
                                        m.authors_tag, other, 100))
        authors = std::to_string(a->solved) + "/" + std::to_string(a->total) + " / " +
                  fmt(a->length_own) + " / " + fmt(a->time_own) + " / " + fmt(a->control_ms, 1);
      md << "| " << mc->spec->label << " | " << id << " | " << ok << "/" << n << " | " << safe
         << "/" << n << " | " << timeout << "/" << stuck << "/" << collision << " | "
         << fmt(mean(lb)) << " | " << fmt(mean(tb)) << " | " << fmt(mean(lo)) << " | "
         << fmt(mean(to)) << " | " << fmt(mean(ct) * 1e3, 3) << " | "
         << fmt(percentile(ct, 0.95) * 1e3, 3) << " | " << paper << " | " << authors << " |\n";
    }
    if (options.figures) {
      const std::string png = options.output_dir + "/" + mc->spec->id + ".png";
      writeFigure(*mc, of_map, method_ids, png);
    }
  }
  md << "\nFiles: `tasks.csv` (one row per task: status, safety, length, time, control time), "
        "`config/<method>.yaml` (resolved presets), `<map>.png` (trajectories over the "
        "elevation map, failed runs dashed; violet = untraversable).\n";
  summary.markdown = md.str();
  summary.table_path = options.output_dir + "/table1.md";
  writeFileAtomically(summary.table_path, summary.markdown);
  progress << "table1: wrote " << summary.table_path << "\n";
  return summary;
}

}  // namespace terranav
