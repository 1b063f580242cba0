#include "terranav/experiments/table1.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <optional>
#include <ostream>
#include <sstream>
#include <thread>

#include "table1_records.hpp"
#include "table1_report.hpp"
#include "table1_spec.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/experiments/result_store.hpp"
#include "terranav/navigation/trajectory_check.hpp"
#include "terranav/planners/global/global_planner.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace table1 {
namespace {

/// One task of one (map, method) pair; results are stored by index in a fixed order.
struct Job {
  const PairContext* pair;
  const NavTask* task;
  std::string key;  ///< <map>_<method>_<task id>, the job key in the result store
  Fingerprint fingerprint;
};

// The map with this spec, its tasks (the first options.tasks) and its safety predicate.
std::unique_ptr<MapContext> loadMap(const MapSpec& spec, const Table1Options& options,
                                    bool have_authors) {
  auto mc = std::make_unique<MapContext>();
  mc->spec = &spec;
  if (spec.authors_index > 0)
    TERRANAV_REQUIRE(
        have_authors, "bench table1", "--authors-data",
        "map " + std::string(spec.id) + " needs the authors' folder (with data/map_1.xml)",
        options.authors_data_dir);
  ScenarioContext context;
  context.authors_data_dir = options.authors_data_dir;
  mc->input_files = {options.source_dir + "/scenarios/" + spec.scenario};
  Scenario s = loadScenario(mc->input_files[0], context);
  if (!s.robot_file.empty()) mc->input_files.push_back(s.robot_file);
  if (spec.authors_index > 0) {
    const std::string n = std::to_string(spec.authors_index);
    mc->input_files.push_back(options.authors_data_dir + "/data/map_" + n + ".xml");
    mc->input_files.push_back(options.authors_data_dir + "/data/tasks_map_" + n + ".xml");
  }
  mc->map = std::move(s.map);
  mc->solids = std::move(s.solids);
  mc->tasks = std::move(s.tasks);
  mc->robot = s.robot;
  if (options.tasks > 0 && static_cast<int>(mc->tasks.size()) > options.tasks)
    mc->tasks.resize(static_cast<std::size_t>(options.tasks));
  // Safety is judged by one fixed predicate (the robot's limits, the paper's analysis),
  // whatever the method.
  TerrainSetup safety;
  safety.robot = mc->robot;
  mc->safety = std::make_unique<TerrainModel>(mc->map, safety);
  return mc;
}

std::unique_ptr<PairContext> loadPair(const MapContext& mc, const MethodSpec& method,
                                      const std::string& scenarios, bool global) {
  auto pc = std::make_unique<PairContext>();
  pc->map = &mc;
  pc->method = &method;
  pc->preset_file = scenarios + "/controllers/" + method.preset;
  pc->preset = loadControllerPreset(pc->preset_file);
  pc->setup = resolveController(pc->preset, mc.robot);
  pc->terrain = std::make_unique<TerrainModel>(mc.map, pc->setup.terrain);
  pc->cost = std::make_unique<TrajectoryCost>(pc->terrain->costModel());
  if (global) pc->planning = std::make_unique<TerrainPlanningContext>(mc.map, pc->setup.terrain);
  return pc;
}

// What a pair's finished tasks depend on: build, input files, preset, protocol, seed, map size.
Fingerprint pairFingerprint(const PairContext& pc, const Table1Options& o) {
  Fingerprint fp;
  for (const std::string& file : pc.map->input_files) fp.addFile("input", file);
  fp.addFile("preset", pc.preset_file);
  std::ostringstream protocol;
  protocol << std::setprecision(17) << o.seed << ' ' << o.follow.dt << ' ' << o.follow.max_steps
           << ' ' << o.follow.goal_tolerance_m << ' ' << o.follow.stuck_window_steps << ' '
           << o.follow.stuck_min_progress_m << ' ' << o.follow.blocked_steps_to_abort;
  fp.add("resolved_preset", contentHash(toYaml(pc.preset, pc.setup)));
  fp.add("protocol", protocol.str());
  fp.add("map_size",
         toText(pc.map->map.geometry().size_x) + " " + toText(pc.map->map.geometry().size_y));
  // Kinematic fingerprints stay as they were, so earlier stores resume.
  if (o.plant != PlantKind::kKinematic) fp.add("plant", toString(o.plant));
  if (o.reference != "line") fp.add("reference", o.reference);
  if (o.replay_bullet) fp.add("replay", "bullet");
  return fp;
}

std::vector<Job> makeJobs(const std::vector<std::unique_ptr<PairContext>>& pairs,
                          const Table1Options& o) {
  std::vector<Job> jobs;
  for (const auto& pc : pairs) {
    const Fingerprint base = pairFingerprint(*pc, o);
    for (const NavTask& t : pc->map->tasks) {
      Fingerprint fp = base;
      std::ostringstream task;
      task << std::setprecision(17) << t.start.x << ' ' << t.start.y << ' ' << t.start.yaw << ' '
           << t.goal.x << ' ' << t.goal.y << ' ' << t.goal.yaw;
      fp.add("task", task.str());
      const std::string suffix =
          (o.plant == PlantKind::kKinematic ? "" : std::string("_") + toString(o.plant)) +
          (o.reference == "line" ? "" : "_" + o.reference) + (o.replay_bullet ? "_replay" : "");
      jobs.push_back({pc.get(), &t,
                      std::string(pc->map->spec->id) + "_" + pc->method->id + "_" +
                          std::to_string(t.id) + suffix,
                      fp});
    }
  }
  return jobs;
}

// A success of the kinematic plant, driven again by the Bullet robot along its executed
// trajectory: the replay's events and whether it reached the end go into the record.
void replayInBullet(const MapContext& mc, const FollowResult& f, double dt, TaskRecord& r) {
  const TrajectoryCheck check =
      checkTrajectory({&mc.map, &mc.solids, &mc.robot}, timedPoses(f.trajectory, dt));
  for (const SimEvent& e : check.events)
    if (!r.hadEvent(toString(e.kind))) r.events.push_back(toString(e.kind));
  r.replay_reached = check.reached;
}

// Runs one job and stores its record.
TaskRecord runJob(const Job& job, const Table1Options& options, const ResultStore& store) {
  MppiParams params = job.pair->setup.mppi;
  params.seed =
      deriveSeed(options.seed, hashText(std::string(job.pair->map->spec->id) + "/" +
                                        job.pair->method->id + "/" + std::to_string(job.task->id)));
  MppiController controller(*job.pair->cost, params);
  const MapContext& mc = *job.pair->map;
  const auto plant = makePlant(options.plant, {&mc.map, &mc.solids, &mc.robot}, params.limits,
                               job.task->start, options.follow.dt);
  // Global reference: Theta* on the map with the method's costs; the straight line when it
  // finds no path.
  Path global_path;
  if (job.pair->planning) {
    PlanRequest request;
    request.planner = "thetastar";
    request.start = job.task->start;
    request.start_yaw_given = true;
    request.goal = job.task->goal;
    const PlanResult plan = planPath(*job.pair->planning, request);
    if (isSolved(plan.status)) global_path = plan.path;
  }
  FollowResult f;
  try {
    f = followTask(controller, mc.safety->validity(), *job.task, *plant, options.follow,
                   global_path.size() >= 2 ? &global_path : nullptr);
  } catch (const InputError& e) {
    // followTask knows the task, not the file it came from: name the scenario here.
    throw InputError(mc.input_files.front() + ": " + e.what());
  }
  TaskRecord r = makeRecord(job.pair->map->spec->id, job.pair->method->id, job.task->id, f);
  if (options.replay_bullet && r.reached()) replayInBullet(mc, f, options.follow.dt, r);
  store.save(job.key, job.fingerprint, serialize(r));
  return r;
}

/// The pending jobs, run on a pool of threads; records land in `records` by job index.
class JobPool {
 public:
  JobPool(const std::vector<Job>& jobs, std::vector<std::size_t> pending,
          std::vector<std::optional<TaskRecord>>& records, const Table1Options& options,
          const ResultStore& store, std::ostream& progress)
      : jobs_(jobs),
        pending_(std::move(pending)),
        records_(records),
        options_(options),
        store_(store),
        progress_(progress) {}

  /// Runs every pending job on `threads` threads; returns how many finished. Throws the first
  /// error a job raised.
  std::size_t run(int threads) {
    start_ = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back([this] { work(); });
    work();
    for (std::thread& t : pool) t.join();
    if (!first_error_.empty()) throw InputError(first_error_);
    return done_;
  }

 private:
  void work() {
    for (;;) {
      const std::size_t n = next_.fetch_add(1);
      if (n >= pending_.size()) return;
      std::optional<TaskRecord> r;
      try {
        r = runJob(jobs_[pending_[n]], options_, store_);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (first_error_.empty()) first_error_ = e.what();
        continue;
      }
      std::lock_guard<std::mutex> lock(mutex_);
      records_[pending_[n]] = std::move(r);
      report(++done_);
    }
  }

  void report(std::size_t done) {
    if (done != pending_.size() && done % std::max<std::size_t>(1, pending_.size() / 20) != 0)
      return;
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    progress_ << "table1: " << done << "/" << pending_.size() << " done, " << fmt(s, 1) << " s\n"
              << std::flush;
  }

  const std::vector<Job>& jobs_;
  const std::vector<std::size_t> pending_;
  std::vector<std::optional<TaskRecord>>& records_;
  const Table1Options& options_;
  const ResultStore& store_;
  std::ostream& progress_;
  std::atomic<std::size_t> next_{0};
  std::mutex mutex_;
  std::size_t done_ = 0;
  std::string first_error_;
  std::chrono::steady_clock::time_point start_;
};

// The requested map and method ids, or every available one (the authors' maps only with their
// folder, methods only with their preset file).
void resolveIds(const Table1Options& o, bool have_authors, std::vector<std::string>& map_ids,
                std::vector<std::string>& method_ids) {
  map_ids = o.maps;
  if (map_ids.empty())
    for (const MapSpec& m : mapSpecs())
      if (m.authors_index == 0 || have_authors) map_ids.emplace_back(m.id);
  method_ids = o.methods;
  if (method_ids.empty())
    for (const MethodSpec& m : methodSpecs())
      if (fs::exists(o.source_dir + "/scenarios/controllers/" + m.preset))
        method_ids.emplace_back(m.id);
}

// The stored record of a job when it belongs to that job; nullopt otherwise.
std::optional<TaskRecord> loadRecord(const Job& job, const ResultStore& store) {
  const std::optional<std::string> text = store.load(job.key, job.fingerprint);
  if (!text) return std::nullopt;
  std::optional<TaskRecord> r = deserialize(*text, store.path(job.key, job.fingerprint));
  if (r && (r->map != job.pair->map->spec->id || r->method != job.pair->method->id ||
            r->task != job.task->id))
    return std::nullopt;
  return r;
}

}  // namespace
}  // namespace table1

Table1Summary runTable1(const Table1Options& options, std::ostream& progress) {
  using namespace table1;
  options.validate();
  const bool have_authors =
      !options.authors_data_dir.empty() && fs::exists(options.authors_data_dir + "/data/map_1.xml");
  std::vector<std::string> map_ids, method_ids;
  resolveIds(options, have_authors, map_ids, method_ids);
  std::vector<std::unique_ptr<MapContext>> maps;
  for (const std::string& id : map_ids) maps.push_back(loadMap(findMap(id), options, have_authors));
  std::vector<std::unique_ptr<PairContext>> pairs;
  for (const auto& mc : maps)
    for (const std::string& id : method_ids)
      pairs.push_back(loadPair(*mc, findMethod(id), options.source_dir + "/scenarios",
                               options.reference == "global"));

  const std::vector<Job> jobs = makeJobs(pairs, options);
  const ResultStore store(options.output_dir + "/.runs", ".txt");
  fs::create_directories(store.dir());
  std::vector<std::optional<TaskRecord>> records(jobs.size());
  Table1Summary summary;
  summary.runs = static_cast<int>(jobs.size());
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (options.resume) records[i] = loadRecord(jobs[i], store);
    if (records[i])
      ++summary.resumed;
    else
      pending.push_back(i);
  }
  const int hardware = static_cast<int>(std::thread::hardware_concurrency());
  const int threads =
      std::max(1, std::min<int>(options.threads > 0 ? options.threads : hardware,
                                static_cast<int>(std::max<std::size_t>(1, pending.size()))));
  progress << "table1: " << jobs.size() << " runs (" << summary.resumed << " resumed, "
           << pending.size() << " to do) on " << threads << " thread(s)\n"
           << std::flush;
  summary.computed = static_cast<int>(
      JobPool(jobs, std::move(pending), records, options, store, progress).run(threads));

  ReportInput report{&options, &maps, &pairs, &method_ids, {}};
  for (const auto& r : records) report.records.push_back(&*r);
  RunInfo info = options.run_info;
  info.resumed = summary.resumed;
  summary.markdown = writeReport(report, info);
  summary.table_path = options.output_dir + "/table1.md";
  progress << "table1: wrote " << summary.table_path << "\n";
  return summary;
}

}  // namespace terranav
