// terranav bench ompl: ompl::tools::Benchmark over the authors' three maps and the simulation
// world with every registered planner (A*, Theta* and Lazy Theta* included, as OMPL planners),
// all on one validity predicate and one cost objective. Per (map, query) experiment one forked
// process runs two benchmarks (grid planners once: they are deterministic; sampling planners
// --runs times) and writes OMPL .log files; the forks all start from the same OMPL seed state
// (ompl::RNG::setSeed once in the parent, before any planner exists), so results do not depend
// on the order of experiments, and a planner crash loses one experiment, not the run.
// Output folder: logs/*.log (OMPL format, loaded by ompl_benchmark_statistics into
// benchmark.db when the tool is installed), runs.tsv (every run's recomputed metrics),
// summary_<map>.md (success %, median time, cost, length, relative to Theta*) and one PNG per
// map with each planner's first path.

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/planners/global/global_planner.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"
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
};

/// One run's metrics, as written to runs.tsv.
struct RunRow {
  std::string map, planner;
  int query = 0, run = 0;
  bool solved = false, valid = false;
  double time_s = 0, first_time_s = 0, length_m = 0, cost = 0, clearance_m = 0, slope_rad = 0;
};

std::string sourceDirDefault() {
  const char* env = std::getenv("TERRANAV_SOURCE_DIR");
  return env && *env ? env : ".";
}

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
    << r.length_m << '\t' << r.cost << '\t' << r.clearance_m << '\t' << r.slope_rad;
  return o.str();
}

RunRow parseTsv(const std::string& line) {
  std::istringstream in(line);
  RunRow r;
  std::getline(in, r.map, '\t');
  in >> r.query;
  in.ignore();
  std::getline(in, r.planner, '\t');
  in >> r.run >> r.solved >> r.valid >> r.time_s >> r.first_time_s >> r.length_m >> r.cost >>
      r.clearance_m >> r.slope_rad;
  return r;
}

// Runs one experiment group in the current (forked) process and appends rows to `rows_file`;
// writes the first path of each planner to paths/<map>_q<k>_<planner>.csv.
void runGroup(const TerrainPlanningContext& ctx, const std::string& map_name, int query,
              const NavTask& task, const std::vector<std::string>& planners, int runs,
              const BenchOmplOptions& o, const std::string& group) {
  const ObjectiveKind objective = parseObjective(o.objective, "bench ompl");
  auto si = makeSpaceInformation(ctx);
  og::SimpleSetup ss(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  fromPose(task.start, start.get());
  fromPose(task.goal, goal.get());
  ss.setStartAndGoalStates(start, goal, 0.5 * ctx.map().resolution());
  ss.setOptimizationObjective(makeObjective(si, ctx, objective));
  const std::string experiment = map_name + "_q" + std::to_string(query) + "_" + group;
  ompl::tools::Benchmark bench(ss, experiment);
  for (const auto& name : planners) bench.addPlanner(makePlanner(name, si, ctx, objective));
  bench.addExperimentParameter("map", "VARCHAR", map_name);
  bench.addExperimentParameter("query", "INTEGER", std::to_string(query));
  bench.addExperimentParameter("task_id", "INTEGER", std::to_string(task.id));
  bench.addExperimentParameter("objective", "VARCHAR", o.objective);

  auto first_time = std::make_shared<double>(NAN);
  auto run_start = std::make_shared<std::chrono::steady_clock::time_point>();
  auto run_index = std::make_shared<std::map<std::string, int>>();
  std::ofstream rows(o.output_dir + "/runs.tsv.part_" + experiment);
  ss.getProblemDefinition()->setIntermediateSolutionCallback(
      [first_time, run_start](const ob::Planner*, const std::vector<const ob::State*>&,
                              const ob::Cost&) {
        if (std::isnan(*first_time))
          *first_time =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - *run_start).count();
      });
  bench.setPreRunEvent([first_time, run_start](const ob::PlannerPtr&) {
    *first_time = NAN;
    *run_start = std::chrono::steady_clock::now();
  });
  bench.setPostRunEvent([&, first_time, run_index](const ob::PlannerPtr& planner,
                                                   ompl::tools::Benchmark::RunProperties& run) {
    RunRow r;
    r.map = map_name;
    r.query = query;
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
      if (r.run == 0)
        viz::writePathCsv(path, o.output_dir + "/paths/" + map_name + "_q" + std::to_string(query) +
                                    "_" + r.planner + ".csv");
    }
    run["path cost REAL"] = r.solved ? toText(r.cost) : "";
    run["min clearance REAL"] = r.solved ? toText(r.clearance_m) : "";
    run["max slope REAL"] = r.solved ? toText(r.slope_rad) : "";
    run["time to first solution REAL"] = std::isnan(r.first_time_s) ? "" : toText(r.first_time_s);
    run["path valid BOOLEAN"] = r.valid ? "1" : "0";
    rows << tsvLine(r) << "\n";
  });
  ompl::tools::Benchmark::Request req(o.time_limit_s, 4096.0, static_cast<unsigned>(runs), 0.05,
                                      /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                      /*simplify=*/false);
  bench.benchmark(req);
  writeFileAtomically(o.output_dir + "/logs/" + experiment + ".log", benchmarkLogText(bench));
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

// Markdown summary of one map: per planner over all queries and runs; cost and length ratios
// are medians over (query, run) of value / Theta*'s value on the same query.
std::string summarise(const std::string& map_name, const std::vector<RunRow>& rows,
                      const std::vector<std::string>& planner_order, const RunInfo& info,
                      const BenchOmplOptions& o, int queries) {
  std::map<int, const RunRow*> theta;
  for (const RunRow& r : rows)
    if (r.map == map_name && r.planner == "thetastar" && r.solved) theta[r.query] = &r;
  std::ostringstream md;
  md << "# OMPL benchmark: " << map_name << "\n\n"
     << info.markdown() << "- queries: " << queries << ", runs per sampling planner: " << o.runs
     << " (grid planners: 1, deterministic), time limit " << o.time_limit_s
     << " s, objective: " << o.objective << "\n\n"
     << "Cost = integral of (1 + terrain cost) per metre along the path, recomputed for every "
        "planner by the shared evaluator; ratios are medians of value / Theta*'s value on the "
        "same query. Success = exact solution whose dense re-check passed.\n\n"
     << "| planner | runs | success % | median time s | median first solution s | median cost "
        "| median length m | cost / Theta* | length / Theta* | within 5 % of Theta* cost |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& planner : planner_order) {
    std::vector<double> time, first, cost, length, cost_ratio, length_ratio;
    int n = 0, ok = 0;
    std::string name = planner;
    for (const RunRow& r : rows) {
      if (r.map != map_name || r.planner != planner) continue;
      ++n;
      time.push_back(r.time_s);
      if (!(r.solved && r.valid)) continue;
      ++ok;
      if (std::isfinite(r.first_time_s)) first.push_back(r.first_time_s);
      cost.push_back(r.cost);
      length.push_back(r.length_m);
      const auto t = theta.find(r.query);
      if (t != theta.end()) {
        cost_ratio.push_back(r.cost / t->second->cost);
        length_ratio.push_back(r.length_m / t->second->length_m);
      }
    }
    if (n == 0) continue;
    const double cr = median(cost_ratio);
    md << "| " << name << " | " << n << " | " << fmt(100.0 * ok / n, 0) << " | "
       << fmt(median(time)) << " | " << fmt(median(first)) << " | " << fmt(median(cost)) << " | "
       << fmt(median(length)) << " | " << fmt(cr) << " | " << fmt(median(length_ratio)) << " | "
       << (std::isfinite(cr) ? (cr <= 1.05 ? "yes" : "no") : "-") << " |\n";
  }
  return md.str();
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
                                   "--scenarios"};
  for (const auto& s : o.scenarios) args.push_back(s);
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  const RunInfo info = collectRunInfo(static_cast<int>(argv.size()), argv.data(), o.source_dir,
#ifdef NDEBUG
                                      "release"
#else
                                      "debug"
#endif
  );

  std::vector<RunRow> rows;
  std::vector<std::string> map_names;
  for (const std::string& file : o.scenarios) {
    const Scenario scenario = loadInput(file, o.authors_data);
    const std::string map_name = displayName(scenario, file);
    map_names.push_back(map_name);
    PlanningSetup setup;
    if (!scenario.robot_file.empty()) setup.robot = loadRobotParams(scenario.robot_file);
    const TerrainPlanningContext ctx(scenario.map, setup);
    const std::vector<NavTask> queries = pickQueries(ctx, scenario.tasks, o.queries);
    std::cout << map_name << ": " << queries.size() << " queries" << std::endl;
    for (size_t q = 0; q < queries.size(); ++q) {
      for (const auto& [group, list, runs] :
           {std::make_tuple(std::string("grid"), grid, 1),
            std::make_tuple(std::string("sampling"), sampling, o.runs)}) {
        if (list.empty()) continue;
        std::cout << "  query " << q << " (task " << queries[q].id << "), " << group << ": "
                  << list.size() << " planners x " << runs << " runs" << std::endl;
        const pid_t pid = fork();
        if (pid == 0) {
          try {
            runGroup(ctx, map_name, static_cast<int>(q), queries[q], list, runs, o, group);
          } catch (const std::exception& e) {
            std::cerr << "terranav: " << oneLine(e.what()) << "\n";
            _exit(3);
          }
          _exit(0);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
          std::cout << "  query " << q << " " << group << ": experiment process failed (status "
                    << status << "); its log is missing" << std::endl;
        const std::string part =
            o.output_dir + "/runs.tsv.part_" + map_name + "_q" + std::to_string(q) + "_" + group;
        std::ifstream in(part);
        std::string line;
        while (std::getline(in, line))
          if (!line.empty()) rows.push_back(parseTsv(line));
        std::filesystem::remove(part);
      }
    }
    // Figure: each planner's first path of every query on the map.
    viz::LayerFigureSpec spec;
    spec.title = map_name + ": first path of each planner (" + o.objective + " objective)";
    spec.colour_bar_label = "elevation [m]";
    viz::Figure figure = viz::elevationFigure(scenario.map, spec);
    const viz::Rgba blocked{0.35, 0.0, 0.45, 0.45};
    figure.drawMask(ctx.searchGrid().free, 0, blocked);
    figure.addLegendEntry("not valid at every heading", blocked);
    const std::vector<viz::Rgba> colours = {
        {0.9, 0.1, 0.1, 1}, {0.1, 0.3, 0.9, 1}, {0.0, 0.6, 0.2, 1}, {0.9, 0.6, 0.0, 1},
        {0.6, 0.0, 0.7, 1}, {0.0, 0.7, 0.7, 1}, {0.4, 0.4, 0.4, 1}, {0.7, 0.4, 0.2, 1}};
    for (size_t i = 0; i < o.planners.size(); ++i) {
      std::vector<Path> paths;
      for (size_t q = 0; q < queries.size(); ++q) {
        const std::string& name = o.planners[i];
        const std::string csv =
            o.output_dir + "/paths/" + map_name + "_q" + std::to_string(q) + "_" + name + ".csv";
        if (std::filesystem::exists(csv)) paths.push_back(viz::readPathCsv(csv));
      }
      viz::LineStyle style;
      style.colour = colours[i % colours.size()];
      style.width_px = 1.2;
      style.dashed = i >= colours.size();
      viz::drawPathGroup(figure, paths, style, o.planners[i]);
    }
    viz::drawTasks(figure, queries);
    figure.writePng(o.output_dir + "/paths_" + map_name + ".png");
  }

  std::string tsv =
      "map\tquery\tplanner\trun\tsolved\tvalid\ttime_s\tfirst_solution_s\tlength_m\tcost\t"
      "min_clearance_m\tmax_slope_rad\n";
  for (const RunRow& r : rows) tsv += tsvLine(r) + "\n";
  writeFileAtomically(o.output_dir + "/runs.tsv", tsv);
  const std::vector<std::string>& order = o.planners;
  for (const std::string& m : map_names) {
    writeFileAtomically(o.output_dir + "/summary_" + m + ".md",
                        summarise(m, rows, order, info, o, o.queries));
    std::cout << "wrote " << o.output_dir << "/summary_" << m << ".md" << std::endl;
  }
  // SQLite database for Planner Arena, when OMPL's script is installed.
  if (std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") == 0) {
    const std::string db = o.output_dir + "/benchmark.db";
    std::filesystem::remove(db);
    const std::string cmd = "ompl_benchmark_statistics " + o.output_dir + "/logs/*.log -d " + db +
                            " > " + o.output_dir + "/ompl_benchmark_statistics.txt 2>&1";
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
  cmd->add_option("--planners", o->planners, "Planner names (default: all registered)");
  cmd->add_option("--queries", o->queries, "Task pairs per map, spread over the task list")
      ->capture_default_str();
  cmd->add_option("--runs", o->runs, "Runs per sampling planner and query")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "Time limit per run, s")->capture_default_str();
  cmd->add_option("--objective", o->objective, "terrain or length")->capture_default_str();
  cmd->add_option("--seed", o->seed, "OMPL seed, set once per run")->capture_default_str();
  cmd->add_option("--output-dir", o->output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([o] { runBenchOmpl(*o); });
}

}  // namespace terranav::apps
