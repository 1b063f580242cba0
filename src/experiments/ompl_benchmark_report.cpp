#include "ompl_benchmark_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/child_process.hpp"
#include "terranav/viz/bar_chart.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav::ompl_bench {

std::string tsvLine(const BenchmarkRun& r) {
  std::ostringstream o;
  o << std::setprecision(9) << r.map << '\t' << r.query << '\t' << r.planner << '\t' << r.run
    << '\t' << r.solved << '\t' << r.valid << '\t' << r.time_s << '\t' << r.first_time_s << '\t'
    << r.length_m << '\t' << r.cost << '\t' << r.clearance_m << '\t' << r.slope_rad << '\t'
    << r.crashed;
  return o.str();
}

// One row of tsvLine's format; nullopt unless it has its 13 fields, each readable ("nan" too:
// an unsolved run has no first solution time).
std::optional<BenchmarkRun> parseTsv(const std::string& line) {
  std::vector<std::string> f;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, '\t');) f.push_back(field);
  if (f.size() != 13) return std::nullopt;
  // "inf" (clearance on a map without obstacles) and "nan" (no first solution) are values here.
  const auto number = [](const std::string& text, double& value) {
    return io::parseNumber(text, value, true, true);
  };
  BenchmarkRun r;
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

std::optional<std::vector<BenchmarkRun>> parseRows(const std::string& text) {
  std::vector<BenchmarkRun> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    std::optional<BenchmarkRun> r = parseTsv(line);
    if (!r) return std::nullopt;
    rows.push_back(std::move(*r));
  }
  return rows;
}

std::string pathCsvFile(const OmplBenchmarkOptions& o, const std::string& map_name, int query,
                        const std::string& planner) {
  return o.output_dir + "/paths/" + map_name + "_q" + std::to_string(query) + "_" + planner +
         ".csv";
}

namespace {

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
std::vector<PlannerStats> plannerStats(const std::string& map_name,
                                       const std::vector<BenchmarkRun>& rows,
                                       const std::vector<std::string>& planner_order) {
  std::map<int, const BenchmarkRun*> theta;
  for (const BenchmarkRun& r : rows)
    if (r.map == map_name && r.planner == "thetastar" && r.solved) theta[r.query] = &r;
  std::vector<PlannerStats> out;
  for (const std::string& planner : planner_order) {
    PlannerStats s;
    s.planner = planner;
    std::vector<double> time, first, cost, length, cost_ratio, length_ratio;
    for (const BenchmarkRun& r : rows) {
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
                      const RunInfo& info, const OmplBenchmarkOptions& o) {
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
                            const OmplBenchmarkOptions& o) {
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

// Each planner's first path of every query on the map over its elevation.
void writePathFigure(const OmplBenchmarkOptions& o, const BenchMap& bm) {
  const std::string& map_name = bm.name;
  viz::LayerFigureSpec spec;
  spec.title = map_name + ": first path of each planner (" + o.objective + " objective)";
  spec.colour_bar_label = "elevation [m]";
  viz::Figure figure = viz::elevationFigure(bm.scenario.map, spec);
  const viz::Rgba blocked{0.35, 0.0, 0.45, 0.45};
  figure.drawMask(bm.ctx->searchGrid().free, 0, blocked);
  figure.addLegendEntry("not valid at every heading", blocked);
  const std::vector<viz::Rgba> colours = {
      {0.9, 0.1, 0.1, 1}, {0.1, 0.3, 0.9, 1}, {0.0, 0.6, 0.2, 1}, {0.9, 0.6, 0.0, 1},
      {0.6, 0.0, 0.7, 1}, {0.0, 0.7, 0.7, 1}, {0.4, 0.4, 0.4, 1}, {0.7, 0.4, 0.2, 1}};
  for (size_t i = 0; i < o.planners.size(); ++i) {
    std::vector<Path> paths;
    for (size_t q = 0; q < bm.queries.size(); ++q) {
      const std::string csv = pathCsvFile(o, map_name, static_cast<int>(q), o.planners[i]);
      if (std::filesystem::exists(csv)) paths.push_back(viz::readPathCsv(csv));
    }
    viz::LineStyle style;
    style.colour = colours[i % colours.size()];
    style.width_px = 1.2;
    style.dashed = i >= colours.size();
    viz::drawPathGroup(figure, paths, style, o.planners[i]);
  }
  viz::drawTasks(figure, bm.queries);
  figure.writePng(o.output_dir + "/paths_" + map_name + ".png");
}

}  // namespace

void writeReport(const OmplBenchmarkOptions& o, const std::vector<std::unique_ptr<BenchMap>>& maps,
                 const std::vector<BenchmarkRun>& rows, std::ostream& out) {
  for (const auto& m : maps) writePathFigure(o, *m);
  std::string tsv =
      "map\tquery\tplanner\trun\tsolved\tvalid\ttime_s\tfirst_solution_s\tlength_m\tcost\t"
      "min_clearance_m\tmax_slope_rad\tcrashed\n";
  for (const BenchmarkRun& r : rows) tsv += tsvLine(r) + "\n";
  writeFileAtomically(o.output_dir + "/runs.tsv", tsv);
  for (const auto& map : maps) {
    const std::string& m = map->name;
    const std::vector<PlannerStats> stats = plannerStats(m, rows, o.planners);
    writeFileAtomically(o.output_dir + "/summary_" + m + ".md", summarise(m, stats, o.run_info, o));
    out << "wrote " << o.output_dir << "/summary_" << m << ".md" << std::endl;
    if (stats.empty()) continue;  // no planner has runs on this map: no chart
    const std::string file = o.output_dir + "/costs_" + m + ".png";
    viz::writeBarChartPng(costChart(m, stats, o), file);
    out << "wrote " << file << std::endl;
  }
}

void writeStatisticsDb(const OmplBenchmarkOptions& o, const std::vector<std::string>& logs,
                       std::ostream& out) {
  if (logs.empty()) return;
  const std::string db = o.output_dir + "/benchmark.db";
  const std::string report = o.output_dir + "/ompl_benchmark_statistics.txt";
  std::filesystem::remove(db);
  std::vector<std::string> argv = {"ompl_benchmark_statistics"};
  argv.insert(argv.end(), logs.begin(), logs.end());
  argv.insert(argv.end(), {"-d", db});
  const int rc = runProgram(argv, report);
  if (rc == 0)
    out << "wrote " << db << std::endl;
  else if (rc == 127)
    out << "ompl_benchmark_statistics not found (package ompl-demos): no benchmark.db" << std::endl;
  else
    out << "ompl_benchmark_statistics failed; see " << report << std::endl;
}

}  // namespace terranav::ompl_bench
