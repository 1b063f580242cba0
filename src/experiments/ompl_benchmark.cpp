#include "terranav/experiments/ompl_benchmark.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>
#include <tuple>

#include "ompl_benchmark_report.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/child_process.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/experiments/result_store.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/ompl/ompl_tools.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace ompl_bench {
namespace {

/// One (map, query, planner group) experiment: one forked process, one OMPL log.
struct Experiment {
  const BenchMap* map = nullptr;
  int query = 0;
  std::string group;  ///< "grid" or "sampling"
  std::vector<std::string> planners;
  int runs = 1;
  std::string name;      ///< <map>_q<query>_<group>: the log's name and the job key
  std::string log_file;  ///< <output>/logs/<name>.log
  Fingerprint fingerprint;
};

// Up to `count` tasks spread evenly over the task list whose start and goal are valid at every
// heading (so the grid planners, whose robot turns in place, accept them too).
std::vector<NavTask> pickQueries(const TerrainPlanningContext& ctx,
                                 const std::vector<NavTask>& tasks, int count) {
  std::vector<NavTask> out;
  const CostGrid& grid = ctx.searchGrid();
  const auto ok = [&](const Pose2& p) {
    const auto c = grid.geometry.cellAt(p.position());
    return c && grid.free(c->ix, c->iy);
  };
  // More queries than tasks picks every task; long long keeps k * n from overflowing.
  const long long n = static_cast<long long>(tasks.size());
  const long long m = std::min<long long>(count, n);
  for (long long k = 0; k < m; ++k)
    for (long long i = k * n / m; i < (k + 1) * n / m; ++i)
      if (ok(tasks[i].start) && ok(tasks[i].goal)) {
        out.push_back(tasks[i]);
        break;
      }
  return out;
}

/// The --costs preset file, or "" for the built-in costs.
std::string costsFile(const OmplBenchmarkOptions& o) {
  return o.costs.empty() ? ""
                         : controllerPresetPath(o.costs, o.source_dir, "bench ompl", "--costs");
}

// Everything that changes an experiment's rows: the build, the input files, the map's content
// (it may come from a file the scenario names), the query and the options.
Fingerprint experimentFingerprint(const Experiment& e, const OmplBenchmarkOptions& o) {
  const NavTask& task = e.map->queries[e.query];
  const Scenario& s = e.map->scenario;
  const GridGeometry& g = s.map.geometry();
  const Eigen::MatrixXf& z = s.map.elevation();
  Fingerprint fp;
  fp.addFile("scenario", e.map->file);
  if (!s.robot_file.empty()) fp.addFile("robot", s.robot_file);
  if (!costsFile(o).empty()) fp.addFile("costs", costsFile(o));
  std::ostringstream map, query, options;
  map << std::setprecision(17) << e.map->name << ' ' << g.size_x << ' ' << g.size_y << ' '
      << g.resolution << ' ' << g.origin.x() << ' ' << g.origin.y() << ' '
      << contentHash(std::string(reinterpret_cast<const char*>(z.data()),
                                 sizeof(float) * static_cast<std::size_t>(z.size())));
  query << std::setprecision(17) << e.query << ' ' << task.id << ' ' << task.start.x << ' '
        << task.start.y << ' ' << task.start.yaw << ' ' << task.goal.x << ' ' << task.goal.y << ' '
        << task.goal.yaw;
  options << std::setprecision(17) << e.runs << ' ' << o.time_limit_s << ' ' << o.objective << ' '
          << o.seed;
  std::string planners;
  for (const auto& p : e.planners) planners += p + " ";
  return fp.add("map", map.str())
      .add("query", query.str())
      .add("options", options.str())
      .add("planners", planners);
}

// Runs one experiment in the current (forked) process: writes the first path of each planner
// to paths/, then the OMPL log, then (last, so a crash leaves none) the stored rows.
void runExperiment(const Experiment& e, const OmplBenchmarkOptions& o, const ResultStore& store) {
  BenchmarkRequest req;
  req.name = e.name;
  req.map_name = e.map->name;
  req.query = e.query;
  req.task = e.map->queries[e.query];
  req.planners = e.planners;
  req.runs = e.runs;
  req.time_limit_s = o.time_limit_s;
  req.objective = o.objective;
  const std::string marker = store.runningMarker(e.name);
  req.before_run = [marker](const std::string& planner, int run) {
    std::ofstream(marker, std::ios::trunc) << planner << '\t' << run << '\n';
    abortIfRequestedFor(planner);
  };
  const BenchmarkOutcome outcome = runOmplBenchmark(*e.map->ctx, req);
  for (const auto& [planner, path] : outcome.first)
    viz::writePathCsv(path, pathCsvFile(o, e.map->name, e.query, planner));
  writeFileAtomically(e.log_file, outcome.log_text);
  std::string rows;
  for (const BenchmarkRun& r : outcome.runs) rows += tsvLine(r) + "\n";
  store.save(e.name, e.fingerprint, rows);
}

// Before an experiment runs again: removes its stored rows (any fingerprint), log and first
// paths, so that stored rows always belong to the log beside them and a crash leaves nothing
// stale for the summaries, the figure or benchmark.db.
void forgetExperiment(const Experiment& e, const OmplBenchmarkOptions& o,
                      const ResultStore& store) {
  std::error_code ec;
  store.forget(e.name);
  fs::remove(e.log_file, ec);
  for (const auto& p : e.planners) fs::remove(pathCsvFile(o, e.map->name, e.query, p), ec);
}

// The runs of planners that killed the experiment's process: failures without metrics.
void addCrashedRuns(const Experiment& e, const std::vector<std::string>& crashed,
                    std::vector<BenchmarkRun>& rows) {
  for (const std::string& name : crashed)
    for (int k = 0; k < e.runs; ++k) {
      BenchmarkRun r;
      r.map = e.map->name;
      r.query = e.query;
      r.planner = name;
      r.run = k;
      r.time_s = r.first_time_s = NAN;
      r.crashed = true;
      rows.push_back(r);
    }
}

// One forked attempt; "" on success, else how the process ended and in which planner and run.
std::string attemptForked(const Experiment& attempt, const OmplBenchmarkOptions& o,
                          const ResultStore& store, std::string& planner) {
  std::string failure = runInChildProcess([&] {
                          runExperiment(attempt, o, store);
                          return std::string();
                        }).failure;
  const std::string marker = store.runningMarker(attempt.name);
  if (!failure.empty()) {
    std::ifstream running(marker);
    std::string run;
    if (std::getline(running, planner, '\t') && std::getline(running, run))
      failure += " in " + planner + ", run " + run;
  }
  std::error_code ec;
  fs::remove(marker, ec);
  return failure;
}

// Runs an experiment in forked processes. When a process dies inside one planner's run (an
// OMPL assertion or crash), that planner is dropped, its runs are recorded as crashed, and the
// others run again; the stored rows then hold both. nullopt when nothing could be kept.
std::optional<std::vector<BenchmarkRun>> runExperimentForked(const Experiment& e,
                                                             const OmplBenchmarkOptions& o,
                                                             const ResultStore& store,
                                                             std::ostream& out) {
  Experiment attempt = e;
  std::vector<std::string> crashed;
  for (;;) {
    forgetExperiment(e, o, store);
    std::string planner;
    std::string failure = attemptForked(attempt, o, store, planner);
    std::optional<std::vector<BenchmarkRun>> rows;
    if (failure.empty()) {
      if (const auto text = store.load(e.name, e.fingerprint)) rows = parseRows(*text);
      if (!rows) failure = "unreadable rows file";
    }
    if (rows) {
      if (crashed.empty()) return rows;
      addCrashedRuns(e, crashed, *rows);
      std::string text;
      for (const BenchmarkRun& r : *rows) text += tsvLine(r) + "\n";
      store.save(e.name, e.fingerprint, text);
      return rows;
    }
    const auto it = std::find(attempt.planners.begin(), attempt.planners.end(), planner);
    if (it == attempt.planners.end() || attempt.planners.size() == 1) {
      forgetExperiment(e, o, store);  // a half-finished experiment leaves nothing to resume from
      out << "  " << e.name << ": failed (" << failure << "); its log and rows are not kept"
          << std::endl;
      return std::nullopt;
    }
    attempt.planners.erase(it);
    crashed.push_back(planner);
    out << "  " << e.name << ": failed (" << failure << "); running the other "
        << attempt.planners.size() << " planners again without " << planner << std::endl;
  }
}

std::unique_ptr<BenchMap> loadBenchMap(const std::string& file, const OmplBenchmarkOptions& o) {
  auto m = std::make_unique<BenchMap>();
  m->file = file;
  m->scenario = loadInput(file, o.authors_data, "--scenarios");
  m->name = displayName(m->scenario, file);
  m->ctx = std::make_unique<TerrainPlanningContext>(
      m->scenario.map, scenarioTerrainSetup(m->scenario, costsFile(o)));
  m->queries = pickQueries(*m->ctx, m->scenario.tasks, o.queries);
  return m;
}

std::vector<Experiment> makeExperiments(const std::vector<std::unique_ptr<BenchMap>>& maps,
                                        const OmplBenchmarkOptions& o) {
  std::vector<std::string> grid, sampling;
  for (const auto& p : o.planners) (isGridPlannerName(p) ? grid : sampling).push_back(p);
  std::vector<Experiment> experiments;
  for (const auto& m : maps)
    for (size_t q = 0; q < m->queries.size(); ++q)
      for (const auto& [group, list, runs] :
           {std::make_tuple(std::string("grid"), grid, 1),
            std::make_tuple(std::string("sampling"), sampling, o.runs)}) {
        if (list.empty()) continue;
        Experiment e;
        e.map = m.get();
        e.query = static_cast<int>(q);
        e.group = group;
        e.planners = list;
        e.runs = runs;
        e.name = m->name + "_q" + std::to_string(q) + "_" + group;
        e.log_file = o.output_dir + "/logs/" + e.name + ".log";
        e.fingerprint = experimentFingerprint(e, o);
        experiments.push_back(std::move(e));
      }
  return experiments;
}

// The options with the defaults filled in: every registered planner, the four default maps.
OmplBenchmarkOptions resolved(const OmplBenchmarkOptions& in) {
  OmplBenchmarkOptions o = in;
  if (o.scenarios.empty())
    for (const char* s : {"authors_map_1", "authors_map_2", "authors_map_3", "sim_world"})
      o.scenarios.push_back(o.source_dir + "/scenarios/" + s + ".yaml");
  if (o.planners.empty()) o.planners = registeredPlannerNames();
  return o;
}

}  // namespace
}  // namespace ompl_bench

void OmplBenchmarkOptions::validate() const {
  TERRANAV_REQUIRE(runs > 0, "bench ompl", "--runs", "must be positive", toText(runs));
  TERRANAV_REQUIRE(queries > 0, "bench ompl", "--queries", "must be positive", toText(queries));
  checkedDuration(time_limit_s, "bench ompl", "--time-limit");
  checkObjectiveName(objective, "bench ompl --objective");
  const std::vector<std::string>& names = registeredPlannerNames();
  for (const auto& p : planners)
    TERRANAV_REQUIRE(std::find(names.begin(), names.end(), p) != names.end(), "bench ompl",
                     "--planners", "unknown planner", p);
}

OmplBenchmarkSummary runOmplBenchmarkSuite(const OmplBenchmarkOptions& options, std::ostream& out) {
  using namespace ompl_bench;
  options.validate();
  OmplBenchmarkOptions o = resolved(options);
  const ResultStore store(o.output_dir + "/.runs", ".tsv");
  for (const char* dir : {"/logs", "/paths", "/.runs"}) fs::create_directories(o.output_dir + dir);
  store.removeStaleMarkers();  // left by a run that was killed
  setOmplLogLevel(OmplLogLevel::kError);
  setOmplSeed(o.seed);  // once, before any planner exists; every fork inherits this state

  // Every map first, so that the progress lines can count all experiments.
  std::vector<std::unique_ptr<BenchMap>> maps;
  for (const std::string& file : o.scenarios) {
    maps.push_back(loadBenchMap(file, o));
    out << maps.back()->name << ": " << maps.back()->queries.size() << " queries" << std::endl;
  }
  const std::vector<Experiment> experiments = makeExperiments(maps, o);
  OmplBenchmarkSummary summary;
  summary.experiments = static_cast<int>(experiments.size());
  std::vector<BenchmarkRun> rows;
  std::vector<std::string> logs;  // of this call's experiments (older ones may lie beside them)
  for (size_t k = 0; k < experiments.size(); ++k) {
    const Experiment& e = experiments[k];
    std::optional<std::vector<BenchmarkRun>> got;
    if (o.resume && fs::exists(e.log_file))
      if (const auto text = store.load(e.name, e.fingerprint)) got = parseRows(*text);
    out << "[" << k + 1 << "/" << experiments.size() << "] " << e.map->name << " query " << e.query
        << " (task " << e.map->queries[e.query].id << "), " << e.group << ": " << e.planners.size()
        << " planners x " << e.runs << " runs" << (got ? " (resumed)" : "") << std::endl;
    if (got) {
      ++summary.resumed;
    } else if ((got = runExperimentForked(e, o, store, out))) {
      ++summary.ran;
    } else {
      ++summary.failed;
      continue;
    }
    for (BenchmarkRun& r : *got) rows.push_back(std::move(r));
    logs.push_back(e.log_file);
  }
  out << experiments.size() << " experiments: " << summary.resumed << " resumed, " << summary.ran
      << " run, " << summary.failed << " failed" << std::endl;
  o.run_info.resumed = summary.resumed;
  writeReport(o, maps, rows, out);
  writeStatisticsDb(o, logs, out);
  return summary;
}

}  // namespace terranav
