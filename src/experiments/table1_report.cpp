#include "table1_report.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav {

namespace fs = std::filesystem;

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

namespace table1 {
namespace {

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

// The table's title, provenance and protocol paragraphs and its column header.
std::string tableHead(const Table1Options& o, const RunInfo& info) {
  std::ostringstream md;
  const bool bullet = o.plant == PlantKind::kBullet;
  md << "# Table 1: MPPI path following with the paper's terrain cost functions\n\n"
     << info.markdown() << "\n"
     << "Protocol (the authors' runner): "
     << (bullet ? "the four-wheel robot in Bullet (1/240 s steps; the controller's model and "
                  "every other rule unchanged)"
                : "kinematic unicycle")
     << " at dt " << o.follow.dt << " s, reference = "
     << (o.reference == "global"
             ? "a Theta* path on the map with the method's terrain costs (planned once from "
               "the start; its 3 m ahead of the robot, whose end is MPPI's goal; the straight "
               "line where Theta* finds no path), "
             : "straight line from the current pose to the goal rebuilt every step, ")
     << "success = within " << o.follow.goal_tolerance_m << " m of the goal in at most "
     << o.follow.max_steps << " steps. Safe success additionally requires every executed "
     << "pose to pass the shared pose-validity predicate (footprint on the map, its cells "
     << "known and Sock-traversable, plane-fit slope <= 0.2 rad and roughness <= 0.01 m, "
     << "static tip-over margin, chassis clear of the terrain)."
     << (bullet ? " Physically safe: a success with no tipped, slid, stuck or left_map event in "
                  "Bullet (sim_events.hpp); chassis contact alone does not count."
         : o.replay_bullet
             ? " Physically safe: a success whose executed trajectory, replayed on the four-wheel "
               "robot in Bullet (checkTrajectory: the pure-pursuit tracker at the trajectory's own "
               "speeds, then braking), reaches its end with no tipped, slid, stuck or left_map "
               "event (sim_events.hpp); chassis contact alone does not count."
             : "")
     << " Methods: SR / ST = the authors' parameter sets "
     << "unchanged (scenarios/controllers/authors_*.yaml); SR+ / ST+ = tuned presets "
     << "(scenarios/controllers/terranav_*.yaml). Seed " << o.seed << ".\n\n"
     << "Columns: *both* = mean over the tasks of that map solved by every method in this "
     << "table (the paper's rule); *own* = over the method's own successes; failures = timeout "
     << "/ stuck (no 0.1 m progress in 20 s) / collision (every sample in collision for "
     << o.follow.blocked_steps_to_abort << " steps) / tipped (the Bullet robot tipped over or "
     << "left the map); control time = wall time of one "
     << "control computation on this machine (mean and 95th percentile over all steps). "
     << "Paper = its Table 1; authors' files = recomputed from their per-task results.\n\n";
  md << "| map | method | success | safe success | physically safe | failures t/s/c/p | length "
        "both, m | time both, s | length own, m | time own, s | control mean, ms | control p95, "
        "ms | paper: success / length / time | authors' files: success / length own / time own "
        "/ control ms |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  return md.str();
}

// The paper's and the authors' files' figures for one table row, "-" where there are none.
std::string referenceCells(const MapContext& mc, const std::string& id,
                           const std::string& authors_dir) {
  const MethodSpec& m = findMethod(id);
  std::string paper = "-", authors = "-";
  if (const auto p = paperTable1(mc.spec->authors_index, id))
    paper = fmt(p->success_pct, 0) + "% / " + fmt(p->length_m) + " / " + fmt(p->time_s);
  const std::string other = std::string(m.authors_tag) == "sr" ? "trav" : "sr";
  if (const auto a = authorsFigures(authors_dir, mc.spec->authors_index, m.authors_tag, other, 100))
    authors = std::to_string(a->solved) + "/" + std::to_string(a->total) + " / " +
              fmt(a->length_own) + " / " + fmt(a->time_own) + " / " + fmt(a->control_ms, 1);
  return paper + " | " + authors;
}

// One row of the table: method `id` on the map, over the records of that map.
std::string tableRow(const MapContext& mc, const std::string& id,
                     const std::vector<const TaskRecord*>& of_map, const std::set<int>& both,
                     const std::string& authors_dir, bool physical_column) {
  int n = 0, ok = 0, safe = 0, physical = 0, timeout = 0, stuck = 0, collision = 0, tipped = 0;
  std::vector<double> lb, tb, lo, to, ct;
  for (const TaskRecord* r : of_map) {
    if (r->method != id) continue;
    ++n;
    ct.insert(ct.end(), r->control_time_s.begin(), r->control_time_s.end());
    if (r->status == FollowStatus::kTimeout) ++timeout;
    if (r->status == FollowStatus::kStuck) ++stuck;
    if (r->status == FollowStatus::kCollision) ++collision;
    if (r->status == FollowStatus::kTipped) ++tipped;
    if (!r->reached()) continue;
    ++ok;
    if (r->safe) ++safe;
    if (r->physicallySafe()) ++physical;
    lo.push_back(r->path_length_m);
    to.push_back(r->sim_time_s);
    if (both.count(r->task)) {
      lb.push_back(r->path_length_m);
      tb.push_back(r->sim_time_s);
    }
  }
  std::ostringstream md;
  md << "| " << mc.spec->label << " | " << id << " | " << ok << "/" << n << " | " << safe << "/"
     << n << " | " << (physical_column ? std::to_string(physical) + "/" + std::to_string(n) : "-")
     << " | " << timeout << "/" << stuck << "/" << collision << "/" << tipped << " | "
     << fmt(mean(lb)) << " | " << fmt(mean(tb)) << " | " << fmt(mean(lo)) << " | " << fmt(mean(to))
     << " | " << fmt(mean(ct) * 1e3, 3) << " | " << fmt(percentile(ct, 0.95) * 1e3, 3) << " | "
     << referenceCells(mc, id, authors_dir) << " |\n";
  return md.str();
}

// tasks.csv and the resolved configuration of every method.
void writeTasksAndConfig(const ReportInput& in) {
  const Table1Options& o = *in.options;
  std::ostringstream csv;
  csv << kCsvHeader << '\n';
  for (const TaskRecord* r : in.records) csv << csvRow(*r) << '\n';
  writeFileAtomically(o.output_dir + "/tasks.csv", csv.str());
  for (const auto& pc : *in.pairs)
    if (pc->map == in.maps->front().get())
      writeFileAtomically(o.output_dir + "/config/" + pc->method->id + ".yaml",
                          "# resolved from scenarios/controllers/" +
                              std::string(pc->method->preset) + "\n" +
                              toYaml(pc->preset, pc->setup));
}

// Bullet plant or replay: what the successes met physically, per map and method.
std::string physicalTable(const ReportInput& in) {
  std::ostringstream md;
  md << "\n## Physically, in Bullet\n\nOf the runs that reach the goal under the protocol, how "
        "many raised each event on the way"
     << (in.options->replay_bullet ? " of their Bullet replay" : "")
     << " (a run can raise several), and how many are "
        "physically safe (none of tipped, slid, stuck, left_map); and the runs the robot ended "
        "by tipping over or leaving the map.\n\n"
     << "| map | method | successes | with tipped | with slid | with stuck | with chassis contact "
        "| physically safe | runs ended tipped |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& mc : *in.maps)
    for (const std::string& id : *in.method_ids) {
      int ok = 0, tip = 0, slid = 0, stuck = 0, contact = 0, safe = 0, ended = 0;
      for (const TaskRecord* r : in.records) {
        if (r->map != mc->spec->id || r->method != id) continue;
        ended += r->status == FollowStatus::kTipped ? 1 : 0;
        if (!r->reached()) continue;
        ++ok;
        tip += r->hadEvent("tipped") ? 1 : 0;
        slid += r->hadEvent("slid") ? 1 : 0;
        stuck += r->hadEvent("stuck") ? 1 : 0;
        contact += r->hadEvent("chassis_contact") ? 1 : 0;
        safe += r->physicallySafe() ? 1 : 0;
      }
      md << "| " << mc->spec->label << " | " << id << " | " << ok << " | " << tip << " | " << slid
         << " | " << stuck << " | " << contact << " | " << safe << " | " << ended << " |\n";
    }
  return md.str();
}

}  // namespace

std::string writeReport(const ReportInput& in, const RunInfo& info) {
  const Table1Options& o = *in.options;
  writeTasksAndConfig(in);
  std::string md = tableHead(o, info);
  const bool physical = o.plant == PlantKind::kBullet || o.replay_bullet;
  for (const auto& mc : *in.maps) {
    std::vector<const TaskRecord*> of_map;
    for (const TaskRecord* r : in.records)
      if (r->map == mc->spec->id) of_map.push_back(r);
    std::set<int> both;
    for (const NavTask& t : mc->tasks) both.insert(t.id);
    for (const TaskRecord* r : of_map)
      if (!r->reached()) both.erase(r->task);
    for (const std::string& id : *in.method_ids)
      md += tableRow(*mc, id, of_map, both, o.authors_data_dir, physical);
    if (o.figures)
      writeFigure(*mc, of_map, *in.method_ids, o.output_dir + "/" + mc->spec->id + ".png");
  }
  if (physical) md += physicalTable(in);
  md +=
      "\nFiles: `tasks.csv` (one row per task: status, safety, plant, physical safety and "
      "events, length, time, control time), "
      "`config/<method>.yaml` (resolved presets), `<map>.png` (trajectories over the "
      "elevation map, failed runs dashed; violet = untraversable).\n";
  writeFileAtomically(o.output_dir + "/table1.md", md);
  return md;
}

}  // namespace table1
}  // namespace terranav
