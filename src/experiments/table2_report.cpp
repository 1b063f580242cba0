#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include "table2_records.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/statistics.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/viz/colormap.hpp"
#include "terranav/viz/map_figure.hpp"

namespace terranav::table2 {
namespace {

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

double distanceToBox(const Box2& b, const Eigen::Vector2d& p) {
  const double dx = std::max({b.min.x() - p.x(), 0.0, p.x() - b.max.x()});
  const double dy = std::max({b.min.y() - p.y(), 0.0, p.y() - b.max.y()});
  return std::hypot(dx, dy);
}

}  // namespace

WorldFeatures sim_worldFeatures(const Scenario& scenario) {
  // scenarios/sim_world.yaml: the pit and ledge primitives on the platform and the steep ramp's
  // extent (from x = 1.5 to its foot at 2.097, as wide as the platform).
  WorldFeatures f;
  f.pit = {{0.30, 1.34}, {0.60, 1.64}};
  f.ledge = {{-0.22, 1.40}, {-0.18, 1.60}};
  f.steep_ramp = {{1.5, 1.0}, {2.097, 2.0}};
  for (const SolidBox& s : scenario.solids)
    if (s.bottom_m < 0.01 && s.top_m > 0.05 && s.top_m < 0.3) f.bricks.push_back(s.footprint);
  f.robot_half_diagonal_m = 0.5 * std::hypot(scenario.robot.length_m, scenario.robot.width_m);
  return f;
}

void detectEvents(const WorldFeatures& f, RunRecord& r) {
  const Path& t = r.trajectory;
  r.end_to_brick_m = INFINITY;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector2d p = t[i].position();
    r.entered_pit = r.entered_pit || f.pit.contains(p);
    r.entered_steep_ramp = r.entered_steep_ramp || f.steep_ramp.contains(p);
    for (const Box2& b : f.bricks)
      r.touched_brick = r.touched_brick || distanceToBox(b, p) < f.robot_half_diagonal_m;
    if (i > 0) {  // over the ledge: the centre passes its middle line within its width
      const double mid = 0.5 * (f.ledge.min.x() + f.ledge.max.x());
      const Eigen::Vector2d q = t[i - 1].position();
      if ((q.x() - mid) * (p.x() - mid) <= 0 && p.x() != q.x()) {
        const double y = q.y() + (mid - q.x()) / (p.x() - q.x()) * (p.y() - q.y());
        r.crossed_ledge = r.crossed_ledge || (y >= f.ledge.min.y() && y <= f.ledge.max.y());
      }
    }
  }
  if (!t.empty())
    for (const Box2& b : f.bricks)
      r.end_to_brick_m = std::min(r.end_to_brick_m, distanceToBox(b, t.back().position()));
}

std::string outcomeVerdict(int holds, int runs) {
  if (holds == runs) return "reproduced";
  if (wilsonInterval(holds, runs).low > 0.5) return "reproduced in most runs";
  return holds == 0 ? "**not reproduced**" : "partly";
}

std::string methodName(const std::string& method) {
  return method == "mppi_sr" ? "MPPI-SR" : method == "mppi_st" ? "MPPI-ST" : "DWA";
}

std::string label(const std::string& method, const std::string& reference) {
  return methodName(method) + (reference == "route" ? ", route line" : ", global path");
}

std::string RunRecord::serialise() const {
  std::ostringstream s;
  s << "method=" << method << "\nreference=" << reference << "\nseed_index=" << seed_index
    << "\nstatus=" << status << "\nwaypoints_reached=" << waypoints_reached
    << "\nwaypoints=" << waypoints << "\npath_length_m=" << io::doubleText(path_length_m)
    << "\ntravel_time_s=" << io::doubleText(travel_time_s)
    << "\nstep_time_ms=" << io::doubleText(step_time_ms)
    << "\nwall_time_s=" << io::doubleText(wall_time_s) << "\ntipped=" << tipped
    << "\ntouched_brick=" << touched_brick << "\nentered_pit=" << entered_pit
    << "\ncrossed_ledge=" << crossed_ledge << "\nentered_steep_ramp=" << entered_steep_ramp
    << "\nend_to_brick_m=" << io::doubleText(end_to_brick_m) << "\ntrajectory=" << trajectory.size()
    << "\n";
  for (const Pose2& p : trajectory)
    s << io::doubleText(p.x) << " " << io::doubleText(p.y) << " " << io::doubleText(p.yaw) << "\n";
  return s.str();
}

bool RunRecord::parse(const std::string& text, RunRecord& r) {
  std::istringstream in(text);
  std::string line;
  const auto value = [&](const char* key, std::string& out) {
    if (!std::getline(in, line) || line.rfind(std::string(key) + "=", 0) != 0) return false;
    out = line.substr(std::string(key).size() + 1);
    return true;
  };
  std::string v;
  const auto number = [&](const char* key, auto& out) {
    if (!value(key, v)) return false;
    std::istringstream n(v);
    return static_cast<bool>(n >> out);
  };
  std::size_t points = 0;
  if (!value("method", r.method) || !value("reference", r.reference) ||
      !number("seed_index", r.seed_index) || !value("status", r.status) ||
      !number("waypoints_reached", r.waypoints_reached) || !number("waypoints", r.waypoints) ||
      !number("path_length_m", r.path_length_m) || !number("travel_time_s", r.travel_time_s) ||
      !number("step_time_ms", r.step_time_ms) || !number("wall_time_s", r.wall_time_s) ||
      !number("tipped", r.tipped) || !number("touched_brick", r.touched_brick) ||
      !number("entered_pit", r.entered_pit) || !number("crossed_ledge", r.crossed_ledge) ||
      !number("entered_steep_ramp", r.entered_steep_ramp) ||
      !number("end_to_brick_m", r.end_to_brick_m) || !number("trajectory", points))
    return false;
  r.trajectory.clear();
  for (std::size_t i = 0; i < points; ++i) {
    Pose2 p;
    if (!(in >> p.x >> p.y >> p.yaw)) return false;
    r.trajectory.push_back(p);
  }
  return true;
}

namespace {

using Runs = std::vector<const RunRecord*>;

Runs select(const std::vector<RunRecord>& runs, const std::string& method,
            const std::string& reference) {
  Runs out;
  for (const RunRecord& r : runs)
    if (r.method == method && r.reference == reference) out.push_back(&r);
  return out;
}

std::string withInterval(const Interval& i, int digits) {
  if (!std::isfinite(i.estimate)) return "-";
  return num(i.estimate, digits) + " [" + num(i.low, digits) + ", " + num(i.high, digits) + "]";
}

Interval meanOf(const Runs& runs, const std::function<double(const RunRecord&)>& f) {
  std::vector<double> v;
  for (const RunRecord* r : runs) v.push_back(f(*r));
  return meanInterval(v);
}

// The paper's qualitative outcomes: a claim about a method, checked in every run.
struct Claim {
  const char* text;
  std::vector<std::string> methods;
  std::function<bool(const RunRecord&)> holds;
};

std::vector<Claim> claims() {
  return {
      {"MPPI completes the route",
       {"mppi_sr", "mppi_st"},
       [](const RunRecord& r) { return r.completed(); }},
      {"MPPI avoids collision with the bricks",
       {"mppi_sr", "mppi_st"},
       [](const RunRecord& r) { return !r.touched_brick; }},
      {"MPPI avoids falling down the steep ramp",
       {"mppi_sr", "mppi_st"},
       [](const RunRecord& r) { return !r.entered_steep_ramp && !r.tipped; }},
      {"MPPI goes round the pit",
       {"mppi_sr", "mppi_st"},
       [](const RunRecord& r) { return r.waypoints_reached >= 2 && !r.entered_pit; }},
      {"DWA overcomes the ramp and the platform",
       {"dwa"},
       [](const RunRecord& r) { return r.waypoints_reached >= 2; }},
      {"DWA stops at a brick",
       {"dwa"},
       [](const RunRecord& r) { return !r.completed() && r.end_to_brick_m < 0.6; }},
      {"DWA traverses the pit", {"dwa"}, [](const RunRecord& r) { return r.entered_pit; }},
      {"every method crosses the ledge (the map flattens it)",
       {"mppi_sr", "mppi_st", "dwa"},
       [](const RunRecord& r) { return r.crossed_ledge; }},
  };
}

std::string claimsTable(const std::vector<RunRecord>& runs, const std::string& reference) {
  std::ostringstream md;
  md << "| outcome (paper) | runs where it holds | verdict |\n|---|---|---|\n";
  for (const Claim& c : claims()) {
    int n = 0, k = 0;
    std::string per;
    for (const std::string& m : c.methods) {
      const Runs rs = select(runs, m, reference);
      int km = 0;
      for (const RunRecord* r : rs) km += c.holds(*r) ? 1 : 0;
      if (rs.empty()) continue;
      per += (per.empty() ? "" : ", ") + methodName(m) + " " + std::to_string(km) + "/" +
             std::to_string(rs.size());
      n += static_cast<int>(rs.size());
      k += km;
    }
    if (n == 0) continue;
    md << "| " << c.text << " | " << per << " | " << outcomeVerdict(k, n) << " |\n";
  }
  return md.str();
}

std::string numbersTable(const std::vector<RunRecord>& runs, const std::vector<std::string>& refs) {
  std::ostringstream md;
  md << "| method | reference | route completed | waypoints reached | path length, m | travel "
        "time, s | control step, ms | times real time | paper: length / time / step |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& m : table2MethodIds())
    for (const std::string& ref : refs) {
      const Runs rs = select(runs, m, ref);
      if (rs.empty()) continue;
      int done = 0;
      for (const RunRecord* r : rs) done += r->completed() ? 1 : 0;
      const std::string paper = m == "mppi_sr"   ? "26.2 m / 114 s / 21 ms"
                                : m == "mppi_st" ? "25.9 m / 119 s / 90 ms"
                                                 : "stopped at a brick";
      md << "| " << methodName(m) << " | "
         << (ref == "route" ? "route line (paper)" : "Theta* on the live map") << " | "
         << withInterval(wilsonInterval(done, static_cast<int>(rs.size())), 2) << " | "
         << withInterval(meanOf(rs, [](const RunRecord& r) { return r.waypoints_reached; }), 1)
         << " | " << withInterval(meanOf(rs, [](const RunRecord& r) { return r.path_length_m; }), 1)
         << " | " << withInterval(meanOf(rs, [](const RunRecord& r) { return r.travel_time_s; }), 1)
         << " | " << withInterval(meanOf(rs, [](const RunRecord& r) { return r.step_time_ms; }), 3)
         << " | "
         << withInterval(meanOf(rs,
                                [](const RunRecord& r) {
                                  return r.wall_time_s > 0 ? r.travel_time_s / r.wall_time_s : NAN;
                                }),
                         1)
         << " | " << paper << " |\n";
    }
  return md.str();
}

std::string runsCsv(const std::vector<RunRecord>& runs) {
  std::ostringstream csv;
  csv << "method,reference,seed_index,status,waypoints_reached,waypoints,path_length_m,"
         "travel_time_s,step_time_ms,wall_time_s,tipped,touched_brick,entered_pit,crossed_ledge,"
         "entered_steep_ramp,end_to_brick_m\n";
  for (const RunRecord& r : runs)
    csv << r.method << "," << r.reference << "," << r.seed_index << "," << r.status << ","
        << r.waypoints_reached << "," << r.waypoints << "," << io::doubleText(r.path_length_m)
        << "," << io::doubleText(r.travel_time_s) << "," << io::doubleText(r.step_time_ms) << ","
        << io::doubleText(r.wall_time_s) << "," << r.tipped << "," << r.touched_brick << ","
        << r.entered_pit << "," << r.crossed_ledge << "," << r.entered_steep_ramp << ","
        << io::doubleText(r.end_to_brick_m) << "\n";
  return csv.str();
}

// The options after --output that make the same runs again.
std::string reproduceOptions(const Table2Options& o) {
  std::ostringstream s;
  if (!o.methods.empty()) s << " --methods " << io::joined(o.methods, " ");
  if (!o.references.empty()) s << " --references " << io::joined(o.references, " ");
  s << " --seeds " << o.seeds << " --plant " << o.plant;
  if (o.seed != Table2Options{}.seed) s << " --seed " << o.seed;
  if (o.time_limit_s != Table2Options{}.time_limit_s)
    s << " --time-limit " << io::doubleText(o.time_limit_s);
  if (o.command_delay != "none") s << " --command-delay " << o.command_delay;
  return s.str();
}

// The delay each method ran with, as the table's header states it.
std::string commandDelayText(const Table2Options& o) {
  if (o.command_delay == "none") return "none (each command acts from the pose it was computed at)";
  std::ostringstream s;
  const char* separator = "";
  for (const std::string& m : o.methods.empty() ? table2MethodIds() : o.methods) {
    s << separator << methodName(m) << " " << 1e3 * table2CommandDelay(o, m) << " ms";
    separator = ", ";
  }
  s << (o.command_delay == "paper" ? " (the paper's step times; it gives none for DWA)" : "")
    << ": each command acts that long after the pose it was computed at, the previous one in "
       "force until then";
  return s.str();
}

void writeFigure(const Scenario& scenario, const std::vector<RunRecord>& runs,
                 const std::string& reference, const std::string& png) {
  viz::Figure figure = viz::elevationFigure(
      scenario.map,
      viz::elevationSpec("sim_world route: trajectories (" +
                             std::string(reference == "route" ? "route line" : "global path") +
                             " reference, first seed)",
                         scenario.map));
  viz::LineStyle route;
  route.colour = {0.1, 0.1, 0.1, 0.9};
  route.dashed = true;
  route.width_px = 1.5;
  figure.drawPath(scenario.route, route);
  figure.addLegendEntry("route", route);
  int colour = 0;
  for (const std::string& m : table2MethodIds())
    for (const RunRecord* r : select(runs, m, reference))
      if (r->seed_index == 0) {
        viz::LineStyle line;
        line.colour = viz::categoricalColour(colour++);
        line.width_px = 2.0;
        figure.drawPath(r->trajectory, line);
        figure.addLegendEntry(methodName(m) + ": " + r->status, line);
      }
  figure.writePng(png);
}

}  // namespace

std::string writeReport(const Table2Options& o, const Scenario& scenario,
                        const std::vector<RunRecord>& runs, int resumed) {
  std::vector<std::string> refs;
  for (const std::string& ref : {std::string("route"), std::string("global")})
    if (std::any_of(runs.begin(), runs.end(),
                    [&](const RunRecord& r) { return r.reference == ref; }))
      refs.push_back(ref);
  RunInfo info = o.run_info;
  info.resumed = resumed;
  std::ostringstream md;
  md << "# Table 2: the closed loop on sim_world\n\n"
     << info.markdown() << "- runs: " << runs.size() << " (" << o.seeds << " seeds, plant "
     << o.plant << ")\n"
     << "- command delay: " << commandDelayText(o) << "\n\n"
     << "Each run drives the ten-segment route of `scenarios/sim_world.yaml` in the closed loop "
        "(`terranav navigate`): mapping and planning every second from the simulated 160 x 120 "
        "camera, the local controller at 10 Hz on the live map. MPPI-SR and MPPI-ST use the "
        "presets `table2_sr` and `table2_st` (the paper's 300 samples x 30 steps; footprint "
        "0.2 m from `sim_robot`); DWA runs on the live map binarised by Slope-Traversability "
        "with unknown cells blocked and 0.25 m inflation. Reference: the paper's straight line "
        "to the next waypoint, or Theta* on the live map. Intervals: 95 % (Wilson for the "
        "completion rate, Student's t for means over all runs). An outcome is reproduced when it "
        "holds in every run, in most runs when the Wilson interval of its share lies above one "
        "half.\n\n";
  for (const std::string& ref : refs)
    md << "## Outcomes, " << (ref == "route" ? "route line (paper's protocol)" : "global path")
       << "\n\n"
       << claimsTable(runs, ref) << "\n";
  md << "## Numbers\n\n"
     << numbersTable(runs, refs)
     << "\nThe paper's Table 2 (Gazebo, Intel i9-11900KF): MPPI-SR 26.2 m / 114 s / 21 ms, "
        "MPPI-ST 25.9 m / 119 s / 90 ms (path length / travel time / control step).\n";
  AtomicFileSet files;
  files.add(o.output_dir + "/table2.md", md.str());
  files.add(o.output_dir + "/runs.csv", runsCsv(runs));
  std::ostringstream readme;
  readme << "# Table 2: the closed loop on sim_world\n\n"
         << info.markdown()
         << "\nMade by `terranav bench table2` (`src/experiments/table2.cpp`); to reproduce, "
            "from the repository root after `cmake --preset release && cmake --build --preset "
            "release`:\n\n```\nbuild/release/src/apps/terranav bench table2 --output "
         << o.output_dir << reproduceOptions(o)
         << "\n```\n\nFiles: `table2.md` (the paper's outcomes, reproduced or not, and the "
            "numbers with 95 % intervals beside the paper's), `runs.csv` (every run), "
            "`table2_route.png` and `table2_global.png` (the first seed's trajectory of each "
            "method over the ground truth, route dashed, as the paper's Fig. 4). Finished runs "
            "are kept in `.runs/`; a rerun with the same binary and inputs reuses them.\n";
  files.add(o.output_dir + "/README.md", readme.str());
  files.commit();
  for (const std::string& ref : refs)
    writeFigure(scenario, runs, ref, o.output_dir + "/table2_" + ref + ".png");
  return md.str();
}

}  // namespace terranav::table2
