// terranav bench ompl: ompl::tools::Benchmark over the authors' three maps and the simulation
// world with every registered planner (A*, Theta* and Lazy Theta* included, as OMPL planners),
// all on one validity predicate and one cost objective. Per (map, query) experiment one forked
// process runs two benchmarks (grid planners once: they are deterministic; sampling planners
// --runs times) and writes OMPL .log files; the forks all start from the same OMPL seed state
// (ompl::RNG::setSeed once in the parent, before any planner exists), so results do not depend
// on the order of experiments. The planner and run in progress are recorded, so when a planner
// kills its process it is named, dropped from that experiment and counted as crashed, and the
// other planners run again.
// Resume: a finished experiment leaves .runs/<experiment>_<fingerprint>.tsv (its rows, written
// after its log); a later call with the same fingerprint (planners, runs, time limit, objective,
// seed, map and its content, query, task, git revision) reuses it instead of running again.
// Output folder: logs/*.log (OMPL format, loaded by ompl_benchmark_statistics into
// benchmark.db when the tool is installed), runs.tsv (every run's recomputed metrics),
// summary_<map>.md (success %, median time, cost, length, relative to Theta*), one PNG per
// map with each planner's first path (paths_<map>.png) and one with each planner's median cost
// relative to Theta* as a bar chart (costs_<map>.png).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "cli_common.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "commands.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"
#include "terranav/viz/bar_chart.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace terranav::apps {

namespace {

struct BenchOmplOptions {
  std::vector<std::string> scenarios;
  std::string authors_data;
  std::string source_dir;
  std::string output_dir = "results/ompl";
  std::vector<std::string> planners;
  std::string objective = "terrain";
  int queries = 5;
  int runs = 3;  // about 0.6 min per query here (13 sampling planners at 1 s)
  double time_limit_s = 1.0;
  std::uint32_t seed = 1;
  bool no_resume = false;
  std::string costs;  ///< controller preset whose costs the planners use ("" = built-in)
};

/// One run's metrics, as written to runs.tsv.
struct RunRow {
  std::string map, planner;
  int query = 0, run = 0;
  bool solved = false, valid = false;
  double time_s = 0, first_time_s = 0, length_m = 0, cost = 0, clearance_m = 0, slope_rad = 0;
  bool crashed = false;  ///< the planner killed its experiment's process (no metrics)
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
  const int n = static_cast<int>(tasks.size());
  for (int k = 0; k < count && n > 0; ++k)
    for (int i = k * n / count; i < (k + 1) * n / count; ++i)
      if (ok(tasks[i].start) && ok(tasks[i].goal)) {
        out.push_back(tasks[i]);
        break;
      }
  return out;
}

std::string tsvLine(const RunRow& r) {
  std::ostringstream o;
  o << std::setprecision(9) << r.map << '\t' << r.query << '\t' << r.planner << '\t' << r.run
    << '\t' << r.solved << '\t' << r.valid << '\t' << r.time_s << '\t' << r.first_time_s << '\t'
    << r.length_m << '\t' << r.cost << '\t' << r.clearance_m << '\t' << r.slope_rad << '\t'
    << r.crashed;
  return o.str();
}

// One row of tsvLine's format; nullopt unless it has its 13 fields, each readable ("nan" too:
// an unsolved run has no first solution time).
std::optional<RunRow> parseTsv(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, '\t');) f.push_back(field);
  if (f.size() != 13) return std::nullopt;
  // strtod rather than io::parseNumber: "inf" (clearance on a map without obstacles) and "nan"
  // (no first solution) are both values here.
  const auto number = [](const std::string& text, double& value) {
    char* end = nullptr;
    value = std::strtod(text.c_str(), &end);
    return !text.empty() && *end == '\0';
  };
  RunRow r;
  r.map = f[0];
  r.planner = f[2];
  double query = 0, run = 0, solved = 0, valid = 0, crashed = 0;
  bool ok = number(f[1], query) && number(f[3], run) && number(f[4], solved) &&
            number(f[5], valid) && number(f[12], crashed);
  double* const reals[] = {&r.time_s, &r.first_time_s, &r.length_m,
                           &r.cost,   &r.clearance_m,  &r.slope_rad};
  for (int i = 0; i < 6; ++i) ok = ok && number(f[6 + i], *reals[i]);
  if (!ok) return std::nullopt;
  r.query = static_cast<int>(query);
  r.run = static_cast<int>(run);
  r.solved = solved != 0;
  r.valid = valid != 0;
  r.crashed = crashed != 0;
  return r;
}

/// A scenario loaded for the benchmark, with its planning context and chosen queries.
struct BenchMap {
  std::string name;
  Scenario scenario;
  std::unique_ptr<TerrainPlanningContext> ctx;
  std::vector<NavTask> queries;
  std::string content_key;  ///< map geometry, elevation hash and robot file text
};

/// One (map, query, planner group) experiment: one forked process, one OMPL log.
struct Experiment {
  const BenchMap* map = nullptr;
  int query = 0;
  std::string group;  ///< "grid" or "sampling"
  std::vector<std::string> planners;
  int runs = 1;
  std::string name;       ///< <map>_q<query>_<group>, the log's and the experiment's name
  std::string log_file;   ///< <output>/logs/<name>.log
  std::string rows_file;  ///< <output>/.runs/<name>_<fingerprint>.tsv
  /// <output>/.runs/<name>.running: "planner<TAB>run" of the run in progress (names a crash)
  std::string running_file;
};

std::string hex8(std::uint64_t h) {
  std::ostringstream o;
  o << std::hex << std::setw(8) << std::setfill('0') << (h & 0xffffffffULL);
  return o.str();
}

// What a map contributes to the fingerprint besides its name: a changed map file or robot
// preset under the same name must not reuse old rows.
std::string mapContentKey(const Scenario& scenario) {
  const GridGeometry& g = scenario.map.geometry();
  const Eigen::MatrixXf& z = scenario.map.elevation();
  std::ostringstream key;
  key << std::setprecision(17) << g.size_x << ' ' << g.size_y << ' ' << g.resolution << ' '
      << g.origin.x() << ' ' << g.origin.y() << " elevation "
      << hex8(hashText(std::string(reinterpret_cast<const char*>(z.data()),
                                   sizeof(float) * static_cast<std::size_t>(z.size()))));
  if (!scenario.robot_file.empty()) key << " robot " << hashText(readFile(scenario.robot_file));
  return key.str();
}

// Everything that changes an experiment's rows, hashed to 8 hex digits.
std::string fingerprint(const Experiment& e, const BenchOmplOptions& o, const RunInfo& info) {
  const NavTask& task = e.map->queries[e.query];
  std::ostringstream key;
  key << std::setprecision(17) << "planners";
  for (const auto& p : e.planners) key << ' ' << p;
  key << "\nruns " << e.runs << "\ntime_limit_s " << o.time_limit_s << "\nobjective " << o.objective
      << "\nseed " << o.seed << "\nmap " << e.map->name << ' ' << e.map->content_key << "\nquery "
      << e.query << "\ntask " << task.id << ' ' << task.start.x << ' ' << task.start.y << ' '
      << task.start.yaw << ' ' << task.goal.x << ' ' << task.goal.y << ' ' << task.goal.yaw
      << "\ngit " << info.git_revision;
  return hex8(hashText(key.str()));
}

// The rows of an experiment's rows file; nullopt when it is missing or has a malformed line.
std::optional<std::vector<RunRow>> readRows(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return std::nullopt;
  std::vector<RunRow> rows;
  std::istringstream in(readFile(file));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::optional<RunRow> r = parseTsv(line);
    if (!r) return std::nullopt;
    rows.push_back(std::move(*r));
  }
  return rows;
}

std::string pathCsvFile(const BenchOmplOptions& o, const std::string& map_name, int query,
                        const std::string& planner) {
  return o.output_dir + "/paths/" + map_name + "_q" + std::to_string(query) + "_" + planner +
         ".csv";
}

// Runs one experiment in the current (forked) process: writes the first path of each planner
// to paths/, then the OMPL log, then (last, so a crash leaves none) the rows file.
void runExperiment(const Experiment& e, const BenchOmplOptions& o) {
  const TerrainPlanningContext& ctx = *e.map->ctx;
  const std::string& map_name = e.map->name;
  const NavTask& task = e.map->queries[e.query];
  const ObjectiveKind objective = parseObjective(o.objective, "bench ompl");
  auto si = makeSpaceInformation(ctx);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  fromPose(task.start, start.get());
  fromPose(task.goal, goal.get());
  ss.setStartAndGoalStates(start, goal, 0.5 * ctx.map().resolution());
  ss.setOptimizationObjective(makeObjective(si, ctx, objective));
  ompl::tools::Benchmark bench(ss, e.name);
  for (const auto& name : e.planners) bench.addPlanner(makePlanner(name, si, ctx, objective));
  bench.addExperimentParameter("map", "VARCHAR", map_name);
  bench.addExperimentParameter("query", "INTEGER", std::to_string(e.query));
  bench.addExperimentParameter("task_id", "INTEGER", std::to_string(task.id));
  bench.addExperimentParameter("objective", "VARCHAR", o.objective);

  auto first_time = std::make_shared<double>(NAN);
  auto run_start = std::make_shared<std::chrono::steady_clock::time_point>();
  auto run_index = std::make_shared<std::map<std::string, int>>();
  std::string rows;
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [first_time, run_start](const ob::Planner*, const std::vector<const ob::State*>&,
                              const ob::Cost&) {
        if (std::isnan(*first_time))
          *first_time =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - *run_start).count();
      });
  bench.setPreRunEvent([&e, first_time, run_start, run_index](const ob::PlannerPtr& planner) {
    std::ofstream(e.running_file, std::ios::trunc)
        << planner->getName() << '\t' << (*run_index)[planner->getName()] << '\n';
    abortIfRequestedFor(planner->getName());
    *first_time = NAN;
    *run_start = std::chrono::steady_clock::now();
  });
  bench.setPostRunEvent([&, first_time, run_index](const ob::PlannerPtr& planner,
                                                   ompl::tools::Benchmark::RunProperties& run) {
    RunRow r;
    r.map = map_name;
    r.query = e.query;
    r.planner = planner->getName();
    r.run = (*run_index)[r.planner]++;
    const auto pdef = planner->getProblemDefinition();
    r.solved = pdef->hasExactSolution();
    const auto t = run.find("time REAL");
    r.time_s = t != run.end() ? std::atof(t->second.c_str()) : 0.0;
    r.first_time_s = std::isnan(*first_time) ? (r.solved ? r.time_s : NAN) : *first_time;
    if (r.solved) {
      const auto& p = static_cast<const og::PathGeometric&>(*pdef->getSolutionPath());
      Path path;
      for (std::size_t i = 0; i < p.getStateCount(); ++i) path.push_back(toPose(p.getState(i)));
      const PathMetrics m = ctx.evaluate(path);
      r.valid = m.valid;
      r.length_m = m.length_m;
      r.cost = m.cost;
      r.clearance_m = m.min_clearance_m;
      r.slope_rad = m.max_slope_rad;
      if (r.run == 0) viz::writePathCsv(path, pathCsvFile(o, map_name, e.query, r.planner));
    }
    run["path cost REAL"] = r.solved ? toText(r.cost) : "";
    run["min clearance REAL"] = r.solved ? toText(r.clearance_m) : "";
    run["max slope REAL"] = r.solved ? toText(r.slope_rad) : "";
    run["time to first solution REAL"] = std::isnan(r.first_time_s) ? "" : toText(r.first_time_s);
    run["path valid BOOLEAN"] = r.valid ? "1" : "0";
    rows += tsvLine(r) + "\n";
  });
  ompl::tools::Benchmark::Request req(o.time_limit_s, 4096.0, static_cast<unsigned>(e.runs), 0.05,
                                      /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                      /*simplify=*/false);
  bench.benchmark(req);
  writeFileAtomically(e.log_file, benchmarkLogText(bench));
  writeFileAtomically(e.rows_file, rows);
}

// Before an experiment runs again: removes its rows files (any fingerprint), log and first
// paths, so that a rows file always belongs to the log beside it and a crash leaves nothing
// stale for the summaries, the figure or benchmark.db.
void forgetExperiment(const Experiment& e, const BenchOmplOptions& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string prefix = e.name + "_";
  for (const auto& entry : fs::directory_iterator(o.output_dir + "/.runs", ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() == prefix.size() + 12 && file.compare(0, prefix.size(), prefix) == 0 &&
        file.compare(file.size() - 4, 4, ".tsv") == 0)
      fs::remove(entry.path(), ec);
  }
  fs::remove(e.log_file, ec);
  for (const auto& p : e.planners) fs::remove(pathCsvFile(o, e.map->name, e.query, p), ec);
}

// Runs an experiment in forked processes. When a process dies inside one planner's run (an
// OMPL assertion or crash), that planner is dropped, its runs are recorded as crashed, and the
// others run again; the rows file then holds both. nullopt when nothing could be kept.
std::optional<std::vector<RunRow>> runExperimentForked(const Experiment& e,
                                                       const BenchOmplOptions& o) {
  Experiment attempt = e;
  std::vector<std::string> crashed;
  for (;;) {
    forgetExperiment(e, o);
    std::string failure = runInChildProcess([&] {
                            runExperiment(attempt, o);
                            return std::string();
                          }).failure;
    std::string planner, run;
    if (!failure.empty()) {
      std::ifstream running(e.running_file);
      if (std::getline(running, planner, '\t') && std::getline(running, run))
        failure += " in " + planner + ", run " + run;
    }
    std::filesystem::remove(e.running_file);
    std::optional<std::vector<RunRow>> rows;
    if (failure.empty() && !(rows = readRows(e.rows_file))) failure = "unreadable rows file";
    if (rows) {
      if (crashed.empty()) return rows;
      for (const std::string& name : crashed)
        for (int k = 0; k < e.runs; ++k) {
          RunRow r;
          r.map = e.map->name;
          r.query = e.query;
          r.planner = name;
          r.run = k;
          r.time_s = r.first_time_s = NAN;
          r.crashed = true;
          rows->push_back(r);
        }
      std::string text;
      for (const RunRow& r : *rows) text += tsvLine(r) + "\n";
      writeFileAtomically(e.rows_file, text);
      return rows;
    }
    const auto it = std::find(attempt.planners.begin(), attempt.planners.end(), planner);
    if (it == attempt.planners.end() || attempt.planners.size() == 1) {
      forgetExperiment(e, o);  // a half-finished experiment leaves nothing to resume from
      std::cout << "  " << e.name << ": failed (" << failure << "); its log and rows are not kept"
                << std::endl;
      return std::nullopt;
    }
    attempt.planners.erase(it);
    crashed.push_back(planner);
    std::cout << "  " << e.name << ": failed (" << failure << "); running the other "
              << attempt.planners.size() << " planners again without " << planner << std::endl;
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

/// One planner's statistics on one map over all its queries and runs: a row of the summary
/// table and a bar of the cost chart. Ratios are medians over (query, run) of value / Theta*'s
/// value on the same query.
struct PlannerStats {
  std::string planner;
  int runs = 0;
  int successes = 0;  ///< exact solutions whose dense re-check passed
  double median_time_s = NAN, median_first_s = NAN, median_cost = NAN, median_length_m = NAN;
  double cost_ratio = NAN, length_ratio = NAN;
  std::set<int> crashed_queries;  ///< queries where the planner killed its experiment's process
  double successPercent() const { return 100.0 * successes / runs; }
};

// The statistics of each planner of `planner_order` that has runs on the map, in that order.
std::vector<PlannerStats> plannerStats(const std::string& map_name, const std::vector<RunRow>& rows,
                                       const std::vector<std::string>& planner_order) {
  std::map<int, const RunRow*> theta;
  for (const RunRow& r : rows)
    if (r.map == map_name && r.planner == "thetastar" && r.solved) theta[r.query] = &r;
  std::vector<PlannerStats> out;
  for (const std::string& planner : planner_order) {
    PlannerStats s;
    s.planner = planner;
    std::vector<double> time, first, cost, length, cost_ratio, length_ratio;
    for (const RunRow& r : rows) {
      if (r.map != map_name || r.planner != planner) continue;
      ++s.runs;
      if (r.crashed) s.crashed_queries.insert(r.query);
      if (std::isfinite(r.time_s)) time.push_back(r.time_s);
      if (!(r.solved && r.valid)) continue;
      ++s.successes;
      if (std::isfinite(r.first_time_s)) first.push_back(r.first_time_s);
      cost.push_back(r.cost);
      length.push_back(r.length_m);
      const auto t = theta.find(r.query);
      if (t != theta.end()) {
        cost_ratio.push_back(r.cost / t->second->cost);
        length_ratio.push_back(r.length_m / t->second->length_m);
      }
    }
    if (s.runs == 0) continue;
    s.median_time_s = median(time);
    s.median_first_s = median(first);
    s.median_cost = median(cost);
    s.median_length_m = median(length);
    s.cost_ratio = median(cost_ratio);
    s.length_ratio = median(length_ratio);
    out.push_back(std::move(s));
  }
  return out;
}

// Markdown summary of one map: per planner over all queries and runs (plannerStats).
std::string summarise(const std::string& map_name, const std::vector<PlannerStats>& stats,
                      const RunInfo& info, const BenchOmplOptions& o) {
  std::ostringstream md;
  md << "# OMPL benchmark: " << map_name << "\n\n"
     << info.markdown() << "- queries: " << o.queries << ", runs per sampling planner: " << o.runs
     << " (grid planners: 1, deterministic), time limit " << o.time_limit_s
     << " s, objective: " << o.objective << "\n\n"
     << "Cost = integral of (1 + terrain cost) per metre along the path, recomputed for every "
        "planner by the shared evaluator; ratios are medians of value / Theta*'s value on the "
        "same query. Success = exact solution whose dense re-check passed; a crashed run "
        "(the planner killed its experiment's process) counts as a failure.\n\n"
     << "| planner | runs | success % | median time s | median first solution s | median cost "
        "| median length m | cost / Theta* | length / Theta* | within 5 % of Theta* cost |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  std::string crash_notes;
  for (const PlannerStats& s : stats) {
    const double cr = s.cost_ratio;
    md << "| " << s.planner << " | " << s.runs << " | " << fmt(s.successPercent(), 0) << " | "
       << fmt(s.median_time_s) << " | " << fmt(s.median_first_s) << " | " << fmt(s.median_cost)
       << " | " << fmt(s.median_length_m) << " | " << fmt(cr) << " | " << fmt(s.length_ratio)
       << " | " << (std::isfinite(cr) ? (cr <= 1.05 ? "yes" : "no") : "-") << " |\n";
    if (!s.crashed_queries.empty()) {
      crash_notes += "- " + s.planner + " killed the experiment process on quer" +
                     (s.crashed_queries.size() == 1 ? "y" : "ies");
      for (int q : s.crashed_queries) crash_notes += " " + std::to_string(q);
      crash_notes +=
          " (its runs there count as failures; the other planners ran again without it)\n";
    }
  }
  if (!crash_notes.empty()) md << "\nCrashes:\n" << crash_notes;
  return md.str();
}

// Bar chart of one map: per planner (the summary's order) its median cost / Theta*'s, the
// summary's "cost / Theta*" column, with its success rate and median time beside the bar.
viz::BarChartSpec costChart(const std::string& map_name, const std::vector<PlannerStats>& stats,
                            const BenchOmplOptions& o) {
  viz::BarChartSpec chart;
  chart.title = map_name + ": path cost relative to Theta* (median over queries and runs; " +
                toText(o.time_limit_s) + " s)";
  chart.value_label = "cost / Theta* cost";
  chart.axis_min = 0.95;
  chart.reference_lines = {1.0, 1.05};
  for (const PlannerStats& s : stats) {
    std::string note = fmt(s.successPercent(), 0) + " % solved";
    if (std::isfinite(s.median_time_s)) note += ", median " + fmt(s.median_time_s) + " s";
    if (!s.crashed_queries.empty()) note += ", crashed";
    chart.rows.push_back({s.planner, s.cost_ratio, note});
  }
  return chart;
}

// A word for /bin/sh: single-quoted, with embedded single quotes closed and escaped.
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

void runBenchOmpl(const BenchOmplOptions& o_in) {
  BenchOmplOptions o = o_in;
  TERRANAV_REQUIRE(o.runs > 0, "bench ompl", "--runs", "must be positive", toText(o.runs));
  TERRANAV_REQUIRE(o.queries > 0, "bench ompl", "--queries", "must be positive", toText(o.queries));
  TERRANAV_REQUIRE(std::isfinite(o.time_limit_s) && o.time_limit_s > 0, "bench ompl",
                   "--time-limit", "must be positive", toText(o.time_limit_s));
  parseObjective(o.objective, "bench ompl --objective");
  if (o.scenarios.empty())
    for (const char* s : {"authors_map_1", "authors_map_2", "authors_map_3", "sim_world"})
      o.scenarios.push_back(o.source_dir + "/scenarios/" + s + ".yaml");
  if (o.planners.empty()) o.planners = plannerNames();
  for (const auto& p : o.planners)
    TERRANAV_REQUIRE(
        std::find(plannerNames().begin(), plannerNames().end(), p) != plannerNames().end(),
        "bench ompl", "--planners", "unknown planner", p);
  std::vector<std::string> grid, sampling;
  for (const auto& p : o.planners) (isGridPlanner(p) ? grid : sampling).push_back(p);
  std::filesystem::create_directories(o.output_dir + "/logs");
  std::filesystem::create_directories(o.output_dir + "/paths");
  std::filesystem::create_directories(o.output_dir + "/.runs");
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  setOmplSeed(o.seed);  // once, before any planner exists; every fork inherits this state

  std::vector<std::string> args = {"terranav",
                                   "bench",
                                   "ompl",
                                   "--runs",
                                   std::to_string(o.runs),
                                   "--queries",
                                   std::to_string(o.queries),
                                   "--time-limit",
                                   toText(o.time_limit_s),
                                   "--objective",
                                   o.objective,
                                   "--seed",
                                   std::to_string(o.seed),
                                   "--output-dir",
                                   o.output_dir};
  if (!o_in.planners.empty()) args.insert(args.end(), {"--planners", io::joined(o.planners, ",")});
  const std::string costs_file =
      o.costs.empty() ? "" : controllerPresetPath(o.costs, o.source_dir, "bench ompl", "--costs");
  if (!costs_file.empty()) args.insert(args.end(), {"--costs", o.costs});
  args.push_back("--scenarios");
  for (const auto& s : o.scenarios) args.push_back(s);
  const RunInfo info = commandRunInfo(args, o.source_dir);

  // Every map first, so that the progress lines can count all experiments.
  std::vector<std::unique_ptr<BenchMap>> maps;
  for (const std::string& file : o.scenarios) {
    auto m = std::make_unique<BenchMap>();
    m->scenario = loadInput(file, o.authors_data, "--scenarios");
    m->name = displayName(m->scenario, file);
    m->ctx = std::make_unique<TerrainPlanningContext>(
        m->scenario.map, scenarioTerrainSetup(m->scenario, costs_file));
    m->queries = pickQueries(*m->ctx, m->scenario.tasks, o.queries);
    m->content_key = mapContentKey(m->scenario);
    if (!costs_file.empty()) m->content_key += " costs " + hex8(hashText(readFile(costs_file)));
    std::cout << m->name << ": " << m->queries.size() << " queries" << std::endl;
    maps.push_back(std::move(m));
  }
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
        e.rows_file = o.output_dir + "/.runs/" + e.name + "_" + fingerprint(e, o, info) + ".tsv";
        e.running_file = o.output_dir + "/.runs/" + e.name + ".running";
        experiments.push_back(std::move(e));
      }

  std::vector<RunRow> rows;
  int resumed = 0, ran = 0, failed = 0;
  std::vector<std::string> logs;  // of this call's experiments (older ones may lie beside them)
  for (size_t k = 0; k < experiments.size(); ++k) {
    const Experiment& e = experiments[k];
    std::optional<std::vector<RunRow>> got;
    if (!o.no_resume && std::filesystem::exists(e.log_file)) got = readRows(e.rows_file);
    std::cout << "[" << k + 1 << "/" << experiments.size() << "] " << e.map->name << " query "
              << e.query << " (task " << e.map->queries[e.query].id << "), " << e.group << ": "
              << e.planners.size() << " planners x " << e.runs << " runs"
              << (got ? " (resumed)" : "") << std::endl;
    if (got) {
      ++resumed;
    } else if ((got = runExperimentForked(e, o))) {
      ++ran;
    } else {
      ++failed;
      continue;
    }
    for (RunRow& r : *got) rows.push_back(std::move(r));
    logs.push_back(e.log_file);
  }
  std::cout << experiments.size() << " experiments: " << resumed << " resumed, " << ran << " run, "
            << failed << " failed" << std::endl;

  std::vector<std::string> map_names;
  for (const auto& m : maps) {
    const std::string& map_name = m->name;
    map_names.push_back(map_name);
    // Figure: each planner's first path of every query on the map.
    viz::LayerFigureSpec spec;
    spec.title = map_name + ": first path of each planner (" + o.objective + " objective)";
    spec.colour_bar_label = "elevation [m]";
    viz::Figure figure = viz::elevationFigure(m->scenario.map, spec);
    const viz::Rgba blocked{0.35, 0.0, 0.45, 0.45};
    figure.drawMask(m->ctx->searchGrid().free, 0, blocked);
    figure.addLegendEntry("not valid at every heading", blocked);
    const std::vector<viz::Rgba> colours = {
        {0.9, 0.1, 0.1, 1}, {0.1, 0.3, 0.9, 1}, {0.0, 0.6, 0.2, 1}, {0.9, 0.6, 0.0, 1},
        {0.6, 0.0, 0.7, 1}, {0.0, 0.7, 0.7, 1}, {0.4, 0.4, 0.4, 1}, {0.7, 0.4, 0.2, 1}};
    for (size_t i = 0; i < o.planners.size(); ++i) {
      std::vector<Path> paths;
      for (size_t q = 0; q < m->queries.size(); ++q) {
        const std::string csv = pathCsvFile(o, map_name, static_cast<int>(q), o.planners[i]);
        if (std::filesystem::exists(csv)) paths.push_back(viz::readPathCsv(csv));
      }
      viz::LineStyle style;
      style.colour = colours[i % colours.size()];
      style.width_px = 1.2;
      style.dashed = i >= colours.size();
      viz::drawPathGroup(figure, paths, style, o.planners[i]);
    }
    viz::drawTasks(figure, m->queries);
    figure.writePng(o.output_dir + "/paths_" + map_name + ".png");
  }

  std::string tsv =
      "map\tquery\tplanner\trun\tsolved\tvalid\ttime_s\tfirst_solution_s\tlength_m\tcost\t"
      "min_clearance_m\tmax_slope_rad\tcrashed\n";
  for (const RunRow& r : rows) tsv += tsvLine(r) + "\n";
  writeFileAtomically(o.output_dir + "/runs.tsv", tsv);
  for (const std::string& m : map_names) {
    const std::vector<PlannerStats> stats = plannerStats(m, rows, o.planners);
    writeFileAtomically(o.output_dir + "/summary_" + m + ".md", summarise(m, stats, info, o));
    std::cout << "wrote " << o.output_dir << "/summary_" << m << ".md" << std::endl;
    if (stats.empty()) continue;  // no planner has runs on this map: no chart
    const std::string file = o.output_dir + "/costs_" + m + ".png";
    viz::writeBarChartPng(costChart(m, stats, o), file);
    std::cout << "wrote " << file << std::endl;
  }
  // SQLite database for Planner Arena, when OMPL's script is installed.
  if (!logs.empty() && std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") == 0) {
    const std::string db = o.output_dir + "/benchmark.db";
    std::filesystem::remove(db);
    std::string cmd = "ompl_benchmark_statistics";
    for (const std::string& log : logs) cmd += " " + shellQuoted(log);
    cmd += " -d " + shellQuoted(db) + " > " +
           shellQuoted(o.output_dir + "/ompl_benchmark_statistics.txt") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    std::cout << (rc == 0 ? "wrote " + db
                          : "ompl_benchmark_statistics failed; see " + o.output_dir +
                                "/ompl_benchmark_statistics.txt")
              << std::endl;
  } else {
    std::cout << "ompl_benchmark_statistics not found (package ompl-demos): no benchmark.db"
              << std::endl;
  }
}

}  // namespace

void addBenchOmplCommand(CLI::App& app) {
  auto o = std::make_shared<BenchOmplOptions>();
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "ompl", "OMPL benchmark of every registered planner (grid planners included) on terrain");
  cmd->add_option("--scenarios", o->scenarios,
                  "Scenario or map files (default: authors_map_1..3 and sim_world)");
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->add_option("--planners", o->planners,
                  "Planner names, separated by spaces or commas (default: all registered)")
      ->delimiter(',');
  cmd->add_option("--queries", o->queries, "Task pairs per map, spread over the task list")
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "Runs per sampling planner and query")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "Time limit per run, s")->capture_default_str();
  cmd->add_option("--objective", o->objective, "terrain or length")->capture_default_str();
  cmd->add_option("--seed", o->seed, "OMPL seed, set once per run")->capture_default_str();
  cmd->add_option("--output-dir", o->output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--costs", o->costs,
                  "Controller preset (file or name) whose costs, Sock parameters and robot "
                  "overrides the planners use (default: the built-in costs)");
  cmd->add_flag("--no-resume", o->no_resume,
                "Rerun experiments already finished in <output>/.runs");
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([o] { runBenchOmpl(*o); });
}

}  // namespace terranav::apps
