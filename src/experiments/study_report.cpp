// terranav study report: tables, comparisons and figures from a study database.

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

#include "study_db.hpp"
#include "table1_records.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/statistics.hpp"
#include "terranav/core/text_hash.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/experiments/study.hpp"
#include "terranav/viz/bar_chart.hpp"
#include "terranav/viz/colormap.hpp"
#include "terranav/viz/line_chart.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace study {
namespace {

constexpr int kMaxEffectLevels = 12;

std::string levelsText(const TrialRow& r) {
  std::string s;
  for (const auto& [k, v] : r.levels) s += (s.empty() ? "" : ";") + k + "=" + v;
  return s.empty() ? "-" : s;
}

std::string pct(const Interval& i) {
  if (std::isnan(i.estimate)) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(1) << 100 * i.estimate << " [" << 100 * i.low << ", "
    << 100 * i.high << "]";
  return o.str();
}

std::string mean(const Interval& i, int digits) {
  if (std::isnan(i.estimate)) return "-";
  return table1::fmt(i.estimate, digits) + " [" + table1::fmt(i.low, digits) + ", " +
         table1::fmt(i.high, digits) + "]";
}

/// Rates and means of a set of trials.
struct Stats {
  int n = 0, physical_n = 0;
  Interval reached, safe, physically_safe, length, time;
  double control_ms = NAN;
};

Stats statsOf(const std::vector<const TrialRow*>& rows, const std::string& key) {
  Stats s;
  s.n = static_cast<int>(rows.size());
  int reached = 0, safe = 0, physical = 0;
  std::vector<double> length, time, control;
  for (const TrialRow* r : rows) {
    reached += r->reached;
    safe += r->reached && r->safe;
    if (r->physically_safe >= 0) ++s.physical_n, physical += r->physically_safe;
    if (r->reached && r->safe) length.push_back(r->path_length_m), time.push_back(r->sim_time_s);
    if (r->control_mean_ms > 0) control.push_back(r->control_mean_ms);
  }
  s.reached = wilsonInterval(reached, s.n);
  s.safe = wilsonInterval(safe, s.n);
  s.physically_safe = wilsonInterval(physical, s.physical_n);
  s.length = bootstrapMeanInterval(length, hashText(key + "/length"));
  s.time = bootstrapMeanInterval(time, hashText(key + "/time"));
  if (!control.empty()) s.control_ms = meanInterval(control).estimate;
  return s;
}

/// Trials grouped by (family, levels, method); "all" pools the families.
using Groups = std::map<std::string,
                        std::map<std::string, std::map<std::string, std::vector<const TrialRow*>>>>;

Groups groupRows(const std::vector<TrialRow>& rows, bool pool) {
  Groups g;
  for (const TrialRow& r : rows) {
    g[r.family][levelsText(r)][r.method].push_back(&r);
    if (pool) g["all"][levelsText(r)][r.method].push_back(&r);
  }
  return g;
}

/// The factor keys of the trials' levels, in order of first appearance.
std::vector<std::string> levelKeys(const std::vector<TrialRow>& rows) {
  std::vector<std::string> keys;
  for (const TrialRow& r : rows)
    for (const auto& kv : r.levels)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  return keys;
}

/// The method order of the database (first appearance in trial order).
std::vector<std::string> methodOrder(const std::vector<TrialRow>& rows) {
  std::vector<std::string> out;
  for (const TrialRow& r : rows)
    if (std::find(out.begin(), out.end(), r.method) == out.end()) out.push_back(r.method);
  return out;
}

void writeCells(const Groups& groups, const std::vector<std::string>& methods, bool physical,
                std::ostream& md, std::ostream& csv, std::vector<viz::BarRow>& bars) {
  md << "| family | levels | method | trials | reached % | safe success % | "
     << (physical ? "physically safe % | " : "")
     << "length m (safe successes) | sim time s | control ms |\n|---|---|---|---|---|---|"
     << (physical ? "---|" : "") << "---|---|---|\n";
  csv << "family,levels,method,trials,reached,reached_low,reached_high,safe,safe_low,safe_high,"
         "physically_safe,length_m,length_low,length_high,sim_time_s,time_low,time_high,"
         "control_ms\n";
  for (const auto& [family, by_levels] : groups)
    for (const auto& [levels, by_method] : by_levels)
      for (const std::string& m : methods) {
        const auto it = by_method.find(m);
        if (it == by_method.end()) continue;
        const Stats s = statsOf(it->second, family + "|" + levels + "|" + m);
        md << "| " << family << " | " << levels << " | " << m << " | " << s.n << " | "
           << pct(s.reached) << " | " << pct(s.safe) << " | "
           << (physical ? pct(s.physically_safe) + " | " : "") << mean(s.length, 2) << " | "
           << mean(s.time, 1) << " | " << table1::fmt(s.control_ms, 2) << " |\n";
        csv << family << ',' << levels << ',' << m << ',' << s.n;
        for (const Interval& i : {s.reached, s.safe})
          csv << ',' << table1::fmt(i.estimate, 4) << ',' << table1::fmt(i.low, 4) << ','
              << table1::fmt(i.high, 4);
        csv << ',' << table1::fmt(s.physically_safe.estimate, 4);
        for (const Interval& i : {s.length, s.time})
          csv << ',' << table1::fmt(i.estimate, 4) << ',' << table1::fmt(i.low, 4) << ','
              << table1::fmt(i.high, 4);
        csv << ',' << table1::fmt(s.control_ms, 3) << '\n';
        viz::BarRow bar;
        bar.label = family + " " + m + (levels == "-" ? "" : " " + levels);
        bar.value = 100 * s.safe.estimate;
        bar.low = 100 * s.safe.low;
        bar.high = 100 * s.safe.high;
        bar.note = table1::fmt(bar.value, 1) + " % of " + std::to_string(s.n);
        bars.push_back(bar);
      }
}

// Paired comparison of two methods on the trials they share (same scenario, task and seed).
void writeComparison(const std::string& family, const std::string& levels, const std::string& a,
                     const std::vector<const TrialRow*>& ra, const std::string& b,
                     const std::vector<const TrialRow*>& rb, std::ostream& md, std::ostream& csv) {
  std::map<std::string, const TrialRow*> by_key;
  const auto key = [](const TrialRow* r) {
    return r->scenario + "/" + std::to_string(r->task) + "/" + std::to_string(r->seed);
  };
  for (const TrialRow* r : rb) by_key[key(r)] = r;
  int pairs = 0, safe_a = 0, safe_b = 0, only_a = 0, only_b = 0;
  std::vector<double> d_length, d_time;
  for (const TrialRow* x : ra) {
    const auto it = by_key.find(key(x));
    if (it == by_key.end()) continue;
    const TrialRow* y = it->second;
    ++pairs;
    const bool sa = x->reached && x->safe, sb = y->reached && y->safe;
    safe_a += sa, safe_b += sb, only_a += sa && !sb, only_b += sb && !sa;
    if (sa && sb) {
      d_length.push_back(x->path_length_m - y->path_length_m);
      d_time.push_back(x->sim_time_s - y->sim_time_s);
    }
  }
  if (pairs == 0) return;
  const double p = mcnemarExactP(only_a, only_b);
  const std::string seed = family + "|" + levels + "|" + a + "|" + b;
  const Interval dl = bootstrapMeanInterval(d_length, hashText(seed + "/length"));
  const Interval dt = bootstrapMeanInterval(d_time, hashText(seed + "/time"));
  std::string verdict =
      p < 0.05 ? (only_a > only_b ? a : b) + " safer" : "no safe-success difference";
  if (dl.n >= 2 && (dl.high < 0 || dl.low > 0))
    verdict += std::string("; ") + (dl.high < 0 ? a : b) + " shorter";
  md << "| " << family << " | " << levels << " | " << a << " vs " << b << " | " << pairs << " | "
     << safe_a << " / " << safe_b << " | " << only_a << " / " << only_b << " | "
     << table1::fmt(p, 4) << " | " << mean(dl, 3) << " | " << mean(dt, 2) << " | " << verdict
     << " |\n";
  csv << family << ',' << levels << ',' << a << ',' << b << ',' << pairs << ',' << safe_a << ','
      << safe_b << ',' << only_a << ',' << only_b << ',' << table1::fmt(p, 6) << ','
      << table1::fmt(dl.estimate, 4) << ',' << table1::fmt(dl.low, 4) << ','
      << table1::fmt(dl.high, 4) << ',' << table1::fmt(dt.estimate, 4) << ','
      << table1::fmt(dt.low, 4) << ',' << table1::fmt(dt.high, 4) << '\n';
}

void writeComparisons(const Groups& groups, const std::vector<std::string>& methods,
                      std::ostream& md, std::ostream& csv) {
  md << "| family | levels | A vs B | pairs | safe A / B | only A / only B | McNemar p | "
        "length A - B m | sim time A - B s | verdict (5 %) |\n|---|---|---|---|---|---|---|---|"
        "---|---|\n";
  csv << "family,levels,a,b,pairs,safe_a,safe_b,only_a,only_b,mcnemar_p,length_diff_m,"
         "length_diff_low,length_diff_high,time_diff_s,time_diff_low,time_diff_high\n";
  for (const auto& [family, by_levels] : groups)
    for (const auto& [levels, by_method] : by_levels)
      for (std::size_t i = 0; i < methods.size(); ++i)
        for (std::size_t j = i + 1; j < methods.size(); ++j) {
          const auto a = by_method.find(methods[i]), b = by_method.find(methods[j]);
          if (a != by_method.end() && b != by_method.end())
            writeComparison(family, levels, a->first, a->second, b->first, b->second, md, csv);
        }
}

// Marginal rates per level of each factor (the method and every factor with few levels).
void writeEffects(const std::vector<TrialRow>& rows, std::ostream& md) {
  std::vector<std::string> factors{"method"};
  for (const std::string& k : levelKeys(rows)) factors.push_back(k);
  std::map<std::string, std::map<std::string, std::vector<const TrialRow*>>> by;
  for (const TrialRow& r : rows) {
    by["method"][r.method].push_back(&r);
    for (const auto& [k, v] : r.levels) by[k][v].push_back(&r);
  }
  md << "| factor | level | trials | reached % | safe success % | length m (safe successes) |\n"
        "|---|---|---|---|---|---|\n";
  std::vector<std::string> skipped;
  for (const std::string& f : factors) {
    if (by[f].size() > kMaxEffectLevels) {
      skipped.push_back(f);
      continue;
    }
    for (const auto& [level, list] : by[f]) {
      const Stats s = statsOf(list, "effect|" + f + "|" + level);
      md << "| " << f << " | " << level << " | " << s.n << " | " << pct(s.reached) << " | "
         << pct(s.safe) << " | " << mean(s.length, 2) << " |\n";
    }
  }
  if (!skipped.empty()) {
    md << "\nNot tabulated (more than " << kMaxEffectLevels << " levels; see trials.csv):";
    for (const std::string& f : skipped) md << " `" << f << "`";
    md << "\n";
  }
}

// Interaction plots: for each grid factor, safe success per level, one line per method (all
// other factors and the families pooled). Returns the figure files written.
// Where a factor's levels are x: at their values when every level is a number (a weight, a
// width), else at 0, 1, 2, ... with the levels named in the axis label.
std::vector<double> levelPositions(const std::vector<std::string>& levels, const std::string& f,
                                   viz::LineChartSpec& chart) {
  std::vector<double> x;
  for (const std::string& level : levels) {
    double v = 0.0;
    if (!io::parseNumber(level, v)) break;
    x.push_back(v);
  }
  if (x.size() == levels.size()) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    const double pad = 0.08 * std::max(*hi - *lo, 1e-9);
    chart.x_label = f;
    chart.x_min = *lo - pad;
    chart.x_max = *hi + pad;
    return x;
  }
  x.clear();
  chart.x_label = f + ":";
  for (std::size_t i = 0; i < levels.size(); ++i) {
    chart.x_label += (i ? ", " : " ") + std::to_string(i) + " = " + levels[i];
    x.push_back(static_cast<double>(i));
  }
  chart.x_min = -0.25;
  chart.x_max = static_cast<double>(levels.size()) - 0.75;
  return x;
}

std::vector<std::string> writeInteractions(const std::vector<TrialRow>& rows,
                                           const std::vector<std::string>& methods,
                                           const std::string& base) {
  std::vector<std::string> factors = levelKeys(rows);
  factors.erase(std::remove(factors.begin(), factors.end(), "sample"), factors.end());
  std::vector<std::string> files;
  for (const std::string& f : factors) {
    std::vector<std::string> levels;  // in trial order, as the study file lists them
    std::map<std::string, std::map<std::string, std::pair<int, int>>> counts;  // method, level
    for (const TrialRow& r : rows)
      for (const auto& [k, v] : r.levels)
        if (k == f) {
          if (std::find(levels.begin(), levels.end(), v) == levels.end()) levels.push_back(v);
          auto& c = counts[r.method][v];
          ++c.second;
          c.first += r.reached && r.safe;
        }
    if (levels.size() < 2 || levels.size() > kMaxEffectLevels) continue;
    viz::LineChartSpec chart;
    chart.title = "safe success by " + f + " and method (95 % Wilson at each point)";
    const std::vector<double> at = levelPositions(levels, f, chart);
    // Whiskers 3 % of a level's share of the axis apart (0.03 on the index axis).
    const double spread =
        0.03 * (chart.x_max - chart.x_min) / (static_cast<double>(levels.size()) - 0.5);
    chart.y_label = "safe success (%)";
    chart.y_min = 0.0;
    chart.y_max = 100.0;
    for (std::size_t m = 0; m < methods.size(); ++m) {
      viz::LineSeries line, whiskers;
      line.label = methods[m];
      line.colour = whiskers.colour = viz::categoricalColour(static_cast<int>(m));
      line.markers = true;
      whiskers.width_px = 1.0;
      for (std::size_t i = 0; i < levels.size(); ++i) {
        const auto [safe, n] = counts[methods[m]][levels[i]];
        const Interval w = wilsonInterval(safe, n);
        line.x.push_back(at[i]);
        line.y.push_back(100 * w.estimate);
        // A vertical segment per point, the methods' a little apart; NaN breaks the line.
        const double x = at[i] + spread * (static_cast<double>(m) - 0.5 * (methods.size() - 1.0));
        whiskers.x.insert(whiskers.x.end(), {x, x, NAN});
        whiskers.y.insert(whiskers.y.end(), {100 * w.low, 100 * w.high, NAN});
      }
      chart.series.push_back(line);
      chart.series.push_back(whiskers);
    }
    std::string name = "interaction_" + f + ".png";
    std::replace_if(
        name.begin(), name.end(),
        [](char c) { return !std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.'; },
        '_');
    viz::writeLineChartPng(chart, base + name);
    files.push_back(name);
  }
  return files;
}

void writeTrialsCsv(const std::vector<TrialRow>& rows, const std::string& path) {
  const std::vector<std::string> keys = levelKeys(rows);
  std::ostringstream o;
  o << "trial_index,trial_id,scenario,family,task,seed,method";
  for (const std::string& k : keys) o << ',' << k;
  o << ",status,reached,safe,physically_safe,steps,sim_time_s,path_length_m,final_distance_m,"
       "first_fault,events,control_mean_ms,wall_time_s\n";
  o << std::setprecision(10);
  for (const TrialRow& r : rows) {
    o << r.trial_index << ',' << r.trial_id << ',' << r.scenario << ',' << r.family << ',' << r.task
      << ',' << r.seed << ',' << r.method;
    for (const std::string& k : keys) {
      std::string v = "-";
      for (const auto& kv : r.levels)
        if (kv.first == k) v = kv.second;
      o << ',' << v;
    }
    o << ',' << r.status << ',' << r.reached << ',' << r.safe << ','
      << (r.physically_safe < 0 ? "-" : std::to_string(r.physically_safe)) << ',' << r.steps << ','
      << r.sim_time_s << ',' << r.path_length_m << ',' << r.final_distance_m << ','
      << (r.first_fault.empty() ? "-" : r.first_fault) << ',' << (r.events.empty() ? "-" : r.events)
      << ',' << r.control_mean_ms << ',' << r.wall_time_s << '\n';
  }
  writeFileAtomically(path, o.str());
}

}  // namespace
}  // namespace study

std::string reportStudy(const std::string& db_file, const std::string& dir_in, const RunInfo& info,
                        std::ostream& progress) {
  using namespace study;
  TERRANAV_REQUIRE(fs::is_regular_file(db_file), "study report", "DB", "no such database", db_file);
  const StudyDb db(db_file);
  const std::vector<TrialRow> rows = db.rows();
  TERRANAV_REQUIRE(!rows.empty(), db_file, "trials", "the database holds no trial", "0");
  const std::string dir = dir_in.empty() ? fs::path(db_file).parent_path().string() : dir_in;
  fs::create_directories(dir.empty() ? "." : dir);
  const std::string base = dir.empty() ? "" : dir + "/";
  const std::map<std::string, std::string> meta = db.allMeta();
  const auto metaOr = [&](const char* k) {
    const auto it = meta.find(k);
    return it == meta.end() ? std::string("-") : it->second;
  };
  std::set<std::string> families;
  bool physical = false;
  for (const TrialRow& r : rows) families.insert(r.family), physical |= r.physically_safe >= 0;
  const std::vector<std::string> methods = methodOrder(rows);
  const Groups groups = groupRows(rows, families.size() > 1);

  std::ostringstream md, cells, comparisons;
  md << "# Study " << metaOr("study") << "\n\n"
     << metaOr("description") << "\n\n"
     << "- study file: `" << metaOr("spec_file") << "` (content " << metaOr("spec_hash") << ")\n"
     << "- trials in the database: " << rows.size() << " of " << metaOr("trial_count") << "\n"
     << "- trials run by: `" << metaOr("command") << "` at " << metaOr("build_id") << " on "
     << metaOr("machine") << " (" << metaOr("build_flags") << ")\n"
     << "- report: `" << info.command << "` at " << info.git_revision << "\n\n"
     << "A success is safe when every executed pose passes the robot's validity predicate (its "
        "slope and roughness limits and the Sock traversability, as in Table 1). Rates carry "
        "95 % Wilson intervals, means 95 % percentile-bootstrap intervals (2000 resamples, "
        "seeded). Comparisons pair the methods' trials on the same scenario, task and seed (the "
        "same MPPI noise): McNemar's exact test on safe success, a paired bootstrap of the "
        "differences in length and time over the pairs both finished safely.\n\n"
     << "## Cells\n\n";
  std::vector<viz::BarRow> bars;
  writeCells(groups, methods, physical, md, cells, bars);
  md << "\n![Safe success per cell with 95 % intervals](safe_success.png)\n";
  if (methods.size() > 1) {
    md << "\n## Paired comparisons of the methods\n\n";
    writeComparisons(groups, methods, md, comparisons);
  }
  md << "\n## Effects per factor (all families pooled)\n\n";
  writeEffects(rows, md);
  for (const std::string& f : writeInteractions(rows, methods, base))
    md << "\n![Safe success per level and method](" << f << ")\n";
  writeFileAtomically(base + "cells.csv", cells.str());
  if (methods.size() > 1) writeFileAtomically(base + "comparisons.csv", comparisons.str());
  writeTrialsCsv(rows, base + "trials.csv");
  viz::BarChartSpec chart;
  chart.title = "Study " + metaOr("study") + ": safe success (95 % Wilson)";
  chart.value_label = "safe success (%)";
  chart.rows = bars;
  chart.axis_max = 100.0;
  viz::writeBarChartPng(chart, base + "safe_success.png");
  const std::string report = base + "report.md";
  writeFileAtomically(report, md.str());
  progress << "study report: wrote " << report << ", cells.csv, "
           << (methods.size() > 1 ? "comparisons.csv, " : "") << "trials.csv, safe_success.png\n";
  return report;
}

}  // namespace terranav
