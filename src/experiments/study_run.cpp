// terranav study: the trials of a study file on a thread pool, stored in its database.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <map>
#include <memory>
#include <mutex>
#include <ostream>
#include <set>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "study_db.hpp"
#include "study_spec.hpp"
#include "table1_records.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/random.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/experiments/result_store.hpp"
#include "terranav/experiments/study.hpp"
#include "terranav/navigation/path_follower.hpp"
#include "terranav/navigation/plant.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/terrain_planning.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/planners/local/mppi.hpp"

namespace terranav {

namespace fs = std::filesystem;

void StudyOptions::validate() const {
  TERRANAV_REQUIRE(!spec_file.empty(), "study", "SPEC", "a study file is required", "");
  TERRANAV_REQUIRE(shard_count >= 1 && shard_count <= 100000, "study", "--shard",
                   "the shard count must be between 1 and 100000", toText(shard_count));
  TERRANAV_REQUIRE(shard_index >= 0 && shard_index < shard_count, "study", "--shard",
                   "the shard index must be between 0 and count - 1", toText(shard_index));
  TERRANAV_REQUIRE(threads >= 0 && threads <= 1024, "study", "--threads",
                   "must be between 0 (all cores) and 1024", toText(threads));
}

namespace study {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Sets `value` at the dotted `key` of a YAML tree, creating the mappings on the way.
void setAt(YAML::Node node, const std::string& key, const std::string& value) {
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) {
    node[key] = value;
    return;
  }
  setAt(node[key.substr(0, dot)], key.substr(dot + 1), value);
}

std::string presetPath(const Spec& spec, const Method& m, const std::string& source_dir) {
  const bool bare = m.preset.find('/') == std::string::npos;
  std::string path =
      bare ? source_dir + "/scenarios/controllers/" + m.preset
           : (fs::path(m.preset).is_absolute() ? m.preset : source_dir + "/" + m.preset);
  if (bare && fs::path(path).extension() != ".yaml") path += ".yaml";
  TERRANAV_REQUIRE(fs::is_regular_file(path), spec.file, "methods." + m.name + ".preset",
                   "no such controller preset", path);
  return path;
}

/// What the trials of one (scenario, method, preset and robot levels) share; built once.
struct Model {
  std::string preset_file;
  RobotParams robot;  ///< the trial's robot before the preset's overrides (safety)
  ControllerPreset preset;
  ControllerSetup setup;
  std::string resolved_hash;
  std::unique_ptr<TerrainModel> terrain, safety;
  std::unique_ptr<TrajectoryCost> cost;
  std::once_flag planning_once;
  std::unique_ptr<TerrainPlanningContext> planning;
};

/// The study in memory: spec, scenarios, trials and their shared models.
class Study {
 public:
  Study(const StudyOptions& o, const std::string& output_dir) : options_(o) {
    spec_ = loadSpec(o.spec_file);
    scenarios_ = loadScenarios(spec_, o.source_dir, o.authors_data_dir, output_dir + "/scenarios");
    trials_ = expandTrials(spec_, scenarios_);
  }

  const Spec& spec() const { return spec_; }
  const std::vector<StudyScenario>& scenarios() const { return scenarios_; }
  const std::vector<Trial>& trials() const { return trials_; }

  // The model of a trial, built on first use. Not thread-safe: every model is built before
  // the trials run.
  Model& model(const Trial& t) {
    std::string key = std::to_string(t.scenario) + "|" + std::to_string(t.method);
    for (const Setting& s : t.levels)
      if (isPresetKey(s.first) || s.first == "robot") key += "|" + s.first + "=" + s.second;
    std::unique_ptr<Model>& m = models_[key];
    if (!m) m = buildModel(t);
    return *m;
  }

  // The fingerprint of a trial: build id, scenario content, resolved preset, protocol.
  std::string fingerprint(const Trial& t, const Model& m) const {
    Fingerprint fp;
    fp.add("scenario", scenarios_[static_cast<std::size_t>(t.scenario)].content_hash)
        .add("resolved_preset", m.resolved_hash)
        .add("protocol", protocolText(t));
    return fp.fullHex();
  }

 private:
  std::string protocolText(const Trial& t) const {
    const FollowOptions f;
    std::ostringstream o;
    o << std::setprecision(17) << t.seed << ' ' << t.task << ' ' << f.dt << ' ' << f.max_steps
      << ' ' << f.goal_tolerance_m << ' ' << f.stuck_window_steps << ' ' << f.stuck_min_progress_m
      << ' ' << f.blocked_steps_to_abort << ' ' << f.reference_length_m << ' '
      << t.level("reference", "line") << ' ' << t.level("planner", "thetastar") << ' '
      << t.level("plant", "kinematic") << ' ' << spec_.record_trajectories;
    return o.str();
  }

  std::unique_ptr<Model> buildModel(const Trial& t) const {
    const StudyScenario& sc = scenarios_[static_cast<std::size_t>(t.scenario)];
    const Method& method = spec_.methods[static_cast<std::size_t>(t.method)];
    auto m = std::make_unique<Model>();
    m->preset_file = presetPath(spec_, method, options_.source_dir);
    const std::string robot = t.level("robot", "");
    m->robot = sc.scenario.robot;
    if (!robot.empty()) {
      const std::string file = options_.source_dir + "/scenarios/robots/" + robot + ".yaml";
      TERRANAV_REQUIRE(fs::is_regular_file(file), spec_.file, "factors.robot",
                       "no such robot preset under scenarios/robots", robot);
      m->robot = loadRobotParams(file);
    }
    YAML::Node yaml = YAML::Clone(ConfigNode::loadFile(m->preset_file).yaml());
    for (const Setting& s : method.set)
      if (!isProtocolKey(s.first)) setAt(yaml, s.first, s.second);
    for (const Setting& s : t.levels)
      if (isPresetKey(s.first)) setAt(yaml, s.first, s.second);
    const std::string source = spec_.file + " (method " + method.name + ", preset " +
                               fs::path(m->preset_file).filename().string() + ")";
    m->preset = readControllerPreset(ConfigNode(yaml, source), source);
    m->setup = resolveController(m->preset, m->robot);
    // The configuration without its comments (which name files, e.g. the robot's, by path).
    std::istringstream yaml_text(toYaml(m->preset, m->setup));
    std::string resolved;
    for (std::string line; std::getline(yaml_text, line);)
      if (line.rfind('#', 0) != 0) resolved += line + "\n";
    m->resolved_hash = contentHash(resolved);
    m->terrain = std::make_unique<TerrainModel>(sc.scenario.map, m->setup.terrain);
    m->cost = std::make_unique<TrajectoryCost>(m->terrain->costModel());
    TerrainSetup safety;
    safety.robot = m->robot;
    m->safety = std::make_unique<TerrainModel>(sc.scenario.map, safety);
    return m;
  }

  const StudyOptions& options_;
  Spec spec_;
  std::vector<StudyScenario> scenarios_;
  std::vector<Trial> trials_;
  std::map<std::string, std::unique_ptr<Model>> models_;
};

// A method's `set:` value for a protocol key wins over the default, a factor level over both.
std::string protocolLevel(const Study& s, const Trial& t, const std::string& key,
                          const std::string& fallback) {
  std::string v = fallback;
  for (const Setting& set : s.spec().methods[static_cast<std::size_t>(t.method)].set)
    if (set.first == key) v = set.second;
  return t.level(key, v);
}

// The per-step rows of a run: the start, then the pose after each control step with what led
// there.
std::vector<StepRow> stepRows(const FollowResult& f, const NavTask& task) {
  std::vector<StepRow> out;
  const std::size_t n = std::min(f.trajectory.size(), f.step_log.size() + 1);
  for (std::size_t i = 0; i < n; ++i) {
    StepRow p;
    p.x = f.trajectory[i].x;
    p.y = f.trajectory[i].y;
    p.yaw = f.trajectory[i].yaw;
    if (i == 0) {
      p.valid = f.start_valid;
      p.goal_distance_m = distance(f.trajectory[0], task.goal);
    } else {
      const FollowStep& s = f.step_log[i - 1];
      p.has_command = true;
      p.v = s.command.v;
      p.w = s.command.w;
      p.min_cost = s.min_cost;
      p.collision_free = s.collision_free;
      p.valid = s.valid;
      p.goal_distance_m = s.goal_distance_m;
      if (i - 1 < f.control_time_s.size()) p.control_ms = 1e3 * f.control_time_s[i - 1];
    }
    out.push_back(p);
  }
  return out;
}

// Runs one trial; returns its row (without timing) and, when `steps` is given, its steps.
TrialRow runTrial(Study& s, const Trial& t, Model& m, std::vector<StepRow>* steps) {
  const StudyScenario& sc = s.scenarios()[static_cast<std::size_t>(t.scenario)];
  const NavTask& task = sc.scenario.tasks[t.task_index];
  MppiParams params = m.setup.mppi;
  // Common random numbers: every method and level of a (scenario, task, seed) draws the same
  // noise stream, so paired comparisons compare methods, not luck.
  params.seed = deriveSeed(t.seed, hashText(sc.label + "/" + std::to_string(t.task)));
  MppiController controller(*m.cost, params);
  const FollowOptions follow;
  const PlantKind plant_kind =
      parsePlantKind(protocolLevel(s, t, "plant", "kinematic"), s.spec().file, "plant");
  const auto plant = makePlant(plant_kind, {&sc.scenario.map, &sc.scenario.solids, &m.robot},
                               params.limits, task.start, follow.dt);
  Path global;
  if (protocolLevel(s, t, "reference", "line") == "global") {
    std::call_once(m.planning_once, [&] {
      m.planning = std::make_unique<TerrainPlanningContext>(sc.scenario.map, m.setup.terrain);
    });
    PlanRequest request;
    request.planner = protocolLevel(s, t, "planner", "thetastar");
    request.start = task.start;
    request.start_yaw_given = true;
    request.goal = task.goal;
    const PlanResult plan = planPath(*m.planning, request);
    if (isSolved(plan.status)) global = plan.path;
  }
  FollowResult f;
  try {
    f = followTask(controller, m.safety->validity(), task, *plant, follow,
                   global.size() >= 2 ? &global : nullptr);
  } catch (const InputError& e) {
    throw InputError(sc.scenario.source_file + ": " + e.what());
  }
  const Method& method = s.spec().methods[static_cast<std::size_t>(t.method)];
  const table1::TaskRecord r = table1::makeRecord(sc.label, method.name, t.task, f);
  TrialRow row;
  row.trial_id = t.id;
  row.trial_index = static_cast<long long>(t.index);
  row.scenario = sc.label;
  row.family = sc.family;
  row.task = t.task;
  row.seed = static_cast<long long>(t.seed);
  row.method = method.name;
  row.levels = t.levels;
  row.status = toString(r.status);
  row.reached = r.reached();
  row.safe = r.safe;
  row.physically_safe = plant_kind == PlantKind::kKinematic ? -1 : (r.physicallySafe() ? 1 : 0);
  row.steps = r.steps;
  row.sim_time_s = r.sim_time_s;
  row.path_length_m = r.path_length_m;
  row.final_distance_m = r.final_distance_m;
  row.first_fault = r.first_fault;
  row.events = io::joined(r.events, ";");
  row.control_mean_ms = table1::mean(r.control_time_s) * 1e3;
  if (!std::isfinite(row.control_mean_ms)) row.control_mean_ms = 0;
  row.build_id = buildId();
  if (steps) *steps = stepRows(f, task);
  return row;
}

std::string durationText(double s) {
  std::ostringstream o;
  if (s < 90)
    o << static_cast<int>(s + 0.5) << " s";
  else if (s < 5400)
    o << static_cast<int>(s / 60) << " min " << static_cast<int>(s) % 60 << " s";
  else
    o << std::fixed << std::setprecision(1) << s / 3600 << " h";
  return o.str();
}

/// A trial of this shard with its model and fingerprint.
struct ShardTrial {
  const Trial* trial;
  Model* model;
  std::string fingerprint;
};

/// The pending trials on a pool of threads, each committed as it finishes.
class TrialPool {
 public:
  TrialPool(Study& study, StudyDb& db, std::vector<ShardTrial> pending, std::ostream& progress)
      : study_(study), db_(db), pending_(std::move(pending)), progress_(progress) {}

  void run(int threads) {
    start_ = last_report_ = Clock::now();
    std::vector<std::thread> pool;
    for (int i = 1; i < threads; ++i) pool.emplace_back([this] { work(); });
    work();
    for (std::thread& t : pool) t.join();
    if (!first_error_.empty()) throw InputError(first_error_);
  }

  std::size_t done() const { return done_; }
  double trialSeconds() const { return trial_s_; }
  double machinerySeconds() const { return machinery_s_; }

 private:
  void work() {
    for (std::size_t k; (k = next_.fetch_add(1)) < pending_.size();) {
      if (failed_) return;
      const ShardTrial& p = pending_[k];
      try {
        const Clock::time_point t1 = Clock::now();
        const bool record = study_.spec().record_trajectories;
        std::vector<StepRow> steps;
        TrialRow row = runTrial(study_, *p.trial, *p.model, record ? &steps : nullptr);
        const Clock::time_point t2 = Clock::now();
        row.wall_time_s = std::chrono::duration<double>(t2 - t1).count();
        row.fingerprint = p.fingerprint;
        std::lock_guard<std::mutex> lock(mutex_);
        db_.insert(row, record ? &steps : nullptr);
        ++done_;
        trial_s_ += row.wall_time_s;
        machinery_s_ += secondsSince(t2);
        report();
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (first_error_.empty()) first_error_ = e.what();
        failed_ = true;
      }
    }
  }

  // One line at every 5 % and at least every 10 s: a bar, the count, elapsed time and ETA.
  void report() {
    const std::size_t n = pending_.size();
    const bool step = done_ == n || done_ % std::max<std::size_t>(1, n / 20) == 0;
    if (!step && secondsSince(last_report_) < 10.0) return;
    last_report_ = Clock::now();
    const double elapsed = secondsSince(start_);
    const int filled = static_cast<int>(20.0 * done_ / n);
    progress_ << "study " << study_.spec().name << ": [" << std::string(filled, '#')
              << std::string(20 - filled, '.') << "] " << done_ << "/" << n << " trials, "
              << durationText(elapsed);
    if (done_ < n) progress_ << ", ETA " << durationText(elapsed / done_ * (n - done_));
    progress_ << "\n" << std::flush;
  }

  Study& study_;
  StudyDb& db_;
  const std::vector<ShardTrial> pending_;
  std::ostream& progress_;
  std::atomic<std::size_t> next_{0};
  std::atomic<bool> failed_{false};
  std::mutex mutex_;
  std::size_t done_ = 0;
  double trial_s_ = 0, machinery_s_ = 0;
  std::string first_error_;
  Clock::time_point start_, last_report_;
};

std::string outputDir(const StudyOptions& o, const Spec& spec) {
  return o.output_dir.empty() ? "results/studies/" + spec.name : o.output_dir;
}

bool inShard(const StudyOptions& o, const Trial& t) {
  return static_cast<int>(t.index % static_cast<std::size_t>(o.shard_count)) == o.shard_index;
}

}  // namespace
}  // namespace study

void listStudy(const StudyOptions& o, std::ostream& out) {
  using namespace study;
  o.validate();
  const Spec spec = loadSpec(o.spec_file);
  // Generated worlds of a listing go to a private scratch folder.
  const std::string generated =
      fs::temp_directory_path() /
      ("terranav_study_" + spec.name + "_" + std::to_string(static_cast<long>(::getpid())));
  const std::vector<StudyScenario> scenarios =
      loadScenarios(spec, o.source_dir, o.authors_data_dir, generated);
  const std::vector<Trial> trials = expandTrials(spec, scenarios);
  out << "# study " << spec.name << ": " << trials.size() << " trials\n"
      << "index\ttrial_id\tscenario\ttask\tseed\tmethod\tlevels\n";
  for (const Trial& t : trials) {
    if (!inShard(o, t)) continue;
    out << t.index << '\t' << t.id << '\t' << scenarios[static_cast<std::size_t>(t.scenario)].label
        << '\t' << t.task << '\t' << t.seed << '\t'
        << spec.methods[static_cast<std::size_t>(t.method)].name << '\t';
    for (std::size_t i = 0; i < t.levels.size(); ++i)
      out << (i ? ";" : "") << t.levels[i].first << "=" << t.levels[i].second;
    if (t.levels.empty()) out << '-';
    out << '\n';
  }
  fs::remove_all(generated);
}

StudySummary runStudy(const StudyOptions& o, std::ostream& progress) {
  using namespace study;
  o.validate();
  const Clock::time_point start = Clock::now();
  const std::string dir = outputDir(o, loadSpec(o.spec_file));
  fs::create_directories(dir);
  Study s(o, dir);
  StudySummary summary;
  summary.db_file = !o.db_file.empty()  ? o.db_file
                    : o.shard_count > 1 ? dir + "/shard_" + std::to_string(o.shard_index) + "_of_" +
                                              std::to_string(o.shard_count) + ".db"
                                        : dir + "/study.db";
  // Every model of the shard is built (and every preset checked) before the database opens.
  const Clock::time_point models_start = Clock::now();
  std::vector<ShardTrial> shard;
  for (const Trial& t : s.trials())
    if (inShard(o, t)) {
      Model& m = s.model(t);
      shard.push_back({&t, &m, s.fingerprint(t, m)});
    }
  const double models_s = secondsSince(models_start);
  if (!o.resume) fs::remove(summary.db_file);
  StudyDb db(summary.db_file);
  db.setMeta("study", s.spec().name);
  db.setMeta("spec_hash", s.spec().text_hash);
  db.setMeta("spec_file", s.spec().file);
  db.setMeta("description", s.spec().description);
  db.setMeta("build_id", o.run_info.git_revision);
  db.setMeta("machine", o.run_info.machine);
  db.setMeta("build_flags", o.run_info.build_flags);
  db.setMeta("command", o.run_info.command);
  db.setMeta("trial_count", std::to_string(s.trials().size()));

  // Trials stored under the same fingerprint are done.
  const std::map<std::string, std::string> stored = db.fingerprints();
  std::set<std::string> wanted;
  std::vector<ShardTrial> pending;
  for (ShardTrial& p : shard) {
    wanted.insert(p.trial->id);
    ++summary.trials;
    const auto it = stored.find(p.trial->id);
    if (it != stored.end() && it->second == p.fingerprint)
      ++summary.resumed;
    else
      pending.push_back(std::move(p));
  }
  for (const auto& [id, fp] : stored)
    if (!wanted.count(id)) ++summary.pruned;
  if (summary.pruned > 0) db.pruneTo(wanted);
  const int hardware = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const int threads = std::max(
      1, std::min<int>(o.threads > 0 ? o.threads : hardware, static_cast<int>(pending.size())));
  progress << "study " << s.spec().name << ": " << s.trials().size() << " trials";
  if (o.shard_count > 1)
    progress << ", shard " << o.shard_index << "/" << o.shard_count << " holds " << summary.trials;
  progress << "; " << summary.resumed << " stored, " << pending.size() << " to run on " << threads
           << " thread(s)";
  if (summary.pruned > 0)
    progress << "; " << summary.pruned << " trials no longer in the spec removed";
  progress << "\n" << std::flush;
  TrialPool pool(s, db, std::move(pending), progress);
  pool.run(threads);
  summary.computed = static_cast<int>(pool.done());
  if (summary.computed > 0)
    progress << "study " << s.spec().name << ": " << summary.computed << " trials in "
             << durationText(secondsSince(start)) << "; per trial " << std::fixed
             << std::setprecision(1) << 1e3 * pool.trialSeconds() / summary.computed << " ms run, "
             << std::setprecision(2) << 1e3 * pool.machinerySeconds() / summary.computed
             << " ms storing (" << std::setprecision(2)
             << 100.0 * pool.machinerySeconds() / std::max(1e-9, pool.trialSeconds())
             << " % of the run), models and fingerprints in " << durationText(models_s) << "\n";
  progress << "study " << s.spec().name << ": database " << summary.db_file << "\n";
  if (o.report && o.shard_count == 1)
    summary.report_file = reportStudy(summary.db_file, dir, o.run_info, progress);
  return summary;
}

void mergeStudies(const std::string& out_db, const std::vector<std::string>& inputs,
                  std::ostream& progress) {
  TERRANAV_REQUIRE(!inputs.empty(), "study merge", "INPUT", "at least one database to merge", "");
  for (const std::string& in : inputs)
    TERRANAV_REQUIRE(fs::is_regular_file(in), "study merge", "INPUT", "no such database", in);
  study::StudyDb db(out_db);
  for (const std::string& in : inputs) {
    db.mergeFrom(in);
    progress << "study merge: " << in << " merged\n";
  }
  progress << "study merge: " << db.rows().size() << " trials in " << out_db << "\n";
}

}  // namespace terranav
