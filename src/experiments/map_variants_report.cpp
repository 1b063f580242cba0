#include "map_variants_report.hpp"

#include <algorithm>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/statistics.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav::variants {
namespace {

std::string rate(int k, int n) {
  const Interval i = wilsonInterval(k, n);
  return std::to_string(k) + "/" + std::to_string(n) + " = " + table1::fmt(100.0 * i.estimate, 1) +
         " % [" + table1::fmt(100.0 * i.low, 1) + ", " + table1::fmt(100.0 * i.high, 1) + "]";
}

std::string ratesTable(const std::vector<VariantRun>& runs) {
  std::vector<std::string> families, methods;
  for (const VariantRun& r : runs) {
    if (std::find(families.begin(), families.end(), r.family) == families.end())
      families.push_back(r.family);
    if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  std::ostringstream md;
  md << "| family | method | reference | success (95 % CI) | safe success (95 % CI) | mean "
        "length of successes, m | mean sim time of successes, s |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const std::string& f : families)
    for (const std::string& m : methods)
      for (const std::string ref : {"line", "global"}) {
        int n = 0, ok = 0, safe = 0;
        std::vector<double> length, time;
        for (const VariantRun& r : runs) {
          if (r.family != f || r.method != m || r.reference != ref) continue;
          ++n;
          if (!r.record.reached()) continue;
          ++ok;
          safe += r.record.safe ? 1 : 0;
          length.push_back(r.record.path_length_m);
          time.push_back(r.record.sim_time_s);
        }
        if (n == 0) continue;
        md << "| " << f << " | " << m << " | "
           << (ref == std::string("line") ? "straight line (authors)" : "Theta* path") << " | "
           << rate(ok, n) << " | " << rate(safe, n) << " | " << table1::fmt(table1::mean(length))
           << " | " << table1::fmt(table1::mean(time)) << " |\n";
      }
  return md.str();
}

void writeFigure(const Scenario& s, const std::vector<VariantRun>& runs, const std::string& png) {
  viz::Figure figure =
      viz::elevationFigure(s.map, viz::elevationSpec(s.name + ": trajectories", s.map));
  viz::LineStyle line, global;
  line.colour = {0.85, 0.1, 0.1, 0.8};
  line.width_px = 1.5;
  global.colour = {0.1, 0.3, 0.9, 0.8};
  global.width_px = 1.5;
  bool first = true;
  for (const VariantRun& r : runs) {
    if (r.record.map != s.name || r.method != runs.front().method) continue;
    figure.drawPath(r.record.trajectory, r.reference == "line" ? line : global);
    first = false;
  }
  if (!first) {
    figure.addLegendEntry(runs.front().method + ", straight line", line);
    figure.addLegendEntry(runs.front().method + ", Theta* path", global);
  }
  viz::drawTasks(figure, s.tasks);
  figure.writePng(png);
}

}  // namespace

std::string writeVariantsReport(const MapVariantsOptions& o, const std::vector<VariantRun>& runs,
                                const std::vector<const Scenario*>& firsts, int resumed) {
  RunInfo info = o.run_info;
  info.resumed = resumed;
  std::ostringstream md;
  md << "# Randomised variants of the Table 1 maps\n\n"
     << info.markdown() << "- maps: " << o.variants << " per family, " << o.tasks
     << " tasks each (`scenarios/`), seed " << o.seed << "\n\n"
     << "MPPI under the authors' protocol (kinematic unicycle, dt 0.1 s, success within 0.3 m "
        "in 1000 steps, safe = every pose valid) with the straight line to the goal as "
        "reference, and with a Theta* path planned on the map with the method's costs. "
        "Intervals: 95 % Wilson.\n\n"
     << ratesTable(runs);
  std::ostringstream csv;
  csv << "family,reference," << table1::kCsvHeader << "\n";
  for (const VariantRun& r : runs)
    csv << r.family << "," << r.reference << "," << table1::csvRow(r.record) << "\n";
  std::ostringstream readme;
  readme << "# Randomised variants of the Table 1 maps\n\n"
         << info.markdown()
         << "\nMade by `terranav bench variants` (`src/experiments/map_variants.cpp`); to "
            "reproduce, from the repository root after `cmake --preset release && cmake "
            "--build --preset release`:\n\n```\nbuild/release/src/apps/terranav bench variants "
            "--output "
         << o.output_dir << " --variants " << o.variants << " --tasks " << o.tasks << " --seed "
         << o.seed
         << "\n```\n\nFiles: `variants.md` (rates per family, method and reference), "
            "`tasks.csv` (one row per run), `scenarios/` (the generated maps: any command "
            "loads them), `<family>.png` (the first variant: red = straight line, blue = "
            "Theta* path).\n";
  AtomicFileSet files;
  files.add(o.output_dir + "/variants.md", md.str());
  files.add(o.output_dir + "/tasks.csv", csv.str());
  files.add(o.output_dir + "/README.md", readme.str());
  files.commit();
  for (const Scenario* s : firsts) {
    const std::string family = s->name.substr(0, s->name.rfind('_'));
    writeFigure(*s, runs, o.output_dir + "/" + family + ".png");
  }
  return md.str();
}

}  // namespace terranav::variants
