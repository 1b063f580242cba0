#include "terranav/experiments/navigation_run.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <sstream>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/experiments/plant_output.hpp"
#include "terranav/navigation/navigation_loop.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/global/ompl/ompl_tools.hpp"
#include "terranav/terrain/map_io.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

void checkOptions(const NavigationRunOptions& o) {
  const int given = (o.task_id >= 0 ? 1 : 0) + (o.route ? 1 : 0) + (o.line_given ? 1 : 0);
  TERRANAV_REQUIRE(given == 1, "navigate", "--task/--route/--start and --goal",
                   "give exactly one of them", "");
  const std::vector<std::string>& names = registeredPlannerNames();
  TERRANAV_REQUIRE(
      o.planner == "route" || std::find(names.begin(), names.end(), o.planner) != names.end(),
      "navigate", "--planner", "unknown planner (valid: route, " + io::joined(names, ", ") + ")",
      o.planner);
  TERRANAV_REQUIRE(o.local == "mppi" || o.local == "dwa", "navigate", "--local",
                   "must be mppi or dwa", o.local);
  TERRANAV_REQUIRE(o.odometry == "exact" || o.odometry == "drifting", "navigate", "--odometry",
                   "must be exact or drifting", o.odometry);
  TERRANAV_REQUIRE(std::isfinite(o.time_limit_s) && o.time_limit_s >= 0.0 && o.time_limit_s <= 1e6,
                   "navigate", "--time-limit", "must be in [0, 1e6] s (0: automatic)",
                   toText(o.time_limit_s));
  TERRANAV_REQUIRE(o.command_delay_s >= 0.0 && o.command_delay_s < NavigationOptions{}.control_dt_s,
                   "navigate", "--command-delay", "must be in [0, 0.1) s",
                   toText(o.command_delay_s));
  if (!o.output.empty()) viz::requirePngPath(o.output, "navigate", "--output");
}

// The route's first point as the start and the rest as waypoints.
void routeWaypoints(const NavigationRunOptions& o, const Scenario& s, Pose2& start,
                    Path& waypoints) {
  TERRANAV_REQUIRE(s.route.size() >= 2, o.input, "--route", "the scenario has no route", "");
  start = s.route.front();
  waypoints.assign(s.route.begin() + 1, s.route.end());
}

std::string progressLine(const NavigationUpdate& u, std::size_t waypoints) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "t " << std::setw(6) << u.time_s << " s  at ("
       << std::setprecision(2) << u.pose.x << ", " << u.pose.y << ")  waypoint " << u.waypoint + 1
       << "/" << waypoints << "  map known " << std::setprecision(1) << 100.0 * u.known_share
       << " %";
  if (u.planned) line << "  plan " << toString(u.plan);
  line << std::setprecision(1) << "  (map " << 1e3 * u.mapping_s << " ms, model "
       << 1e3 * u.controller_map_s << " ms, plan " << 1e3 * u.planning_s << " ms)";
  return line.str();
}

std::string updatesCsv(const NavigationResult& r) {
  std::ostringstream csv;
  csv << "t_s,x,y,waypoint,known_share,planned,plan_status,mapping_s,controller_map_s,planning_s\n";
  for (const NavigationUpdate& u : r.updates)
    csv << io::doubleText(u.time_s) << "," << io::doubleText(u.pose.x) << ","
        << io::doubleText(u.pose.y) << "," << u.waypoint << "," << io::doubleText(u.known_share)
        << "," << (u.planned ? 1 : 0) << "," << (u.planned ? toString(u.plan) : "") << ","
        << io::doubleText(u.mapping_s) << "," << io::doubleText(u.controller_map_s) << ","
        << io::doubleText(u.planning_s) << "\n";
  return csv.str();
}

// The trajectory (and the route or the start-goal line, dashed) over a live map.
void writeFigure(const ElevationMap& map, const ElevationMap& truth, const Path& waypoints_line,
                 const Path& trajectory, const Path& global_path, const std::string& title,
                 const std::string& png) {
  viz::Figure figure = viz::elevationFigure(map, viz::elevationSpec(title, truth));
  viz::LineStyle route;
  route.colour = {0.15, 0.15, 0.15, 0.9};
  route.dashed = true;
  route.width_px = 1.5;
  figure.drawPath(waypoints_line, route);
  figure.addLegendEntry("route", route);
  if (global_path.size() >= 2) {
    viz::LineStyle plan;
    plan.colour = {0.1, 0.35, 0.9, 0.9};
    plan.width_px = 1.5;
    figure.drawPath(global_path, plan);
    figure.addLegendEntry("global path", plan);
  }
  viz::LineStyle traj;
  traj.colour = {0.85, 0.1, 0.1, 1.0};
  figure.drawPath(trajectory, traj);
  figure.addLegendEntry("trajectory", traj);
  figure.drawMarker(waypoints_line.front().position(), viz::startMarkerStyle());
  figure.drawMarker(waypoints_line.back().position(), viz::goalMarkerStyle());
  figure.writePng(png);
}

// MPPI with the preset, or DWA on the map binarised by the preset's cost terms with the robot's
// limits and inscribed radius.
std::unique_ptr<LocalController> makeLocalController(const NavigationRunOptions& o,
                                                     const ControllerPreset& preset,
                                                     const ControllerSetup& setup) {
  if (o.local == "mppi") return makeMppiLocalController("MPPI " + preset.name, setup, o.seed);
  return makeDwaLocalController("DWA on " + preset.name, setup.terrain,
                                dwaParamsFor(setup.terrain.robot));
}

}  // namespace

void runNavigation(const NavigationRunOptions& o, std::ostream& out) {
  checkOptions(o);
  const Scenario scenario = loadInput(o.input, o.authors_data);
  Pose2 start;
  Path waypoints;
  if (o.route) routeWaypoints(o, scenario, start, waypoints);
  const bool dwa = o.local == "dwa";
  const std::string preset_file =
      o.controller.empty() && !scenario.controller_file.empty() && !dwa
          ? scenario.controller_file
          : controllerPresetPath(
                o.controller.empty() ? (dwa ? "authors_st" : "terranav_sr") : o.controller,
                o.source_dir, "navigate", "--controller");
  const ControllerPreset preset = loadControllerPreset(preset_file);
  const ControllerSetup setup = resolveController(preset, scenario.robot);
  const NavigationWorld world =
      scenarioNavigationWorld(scenario, setup, parsePlantKind(o.plant, "navigate", "--plant"));
  NavigationOptions options;
  options.planner = o.planner;
  options.seed = o.seed;
  options.time_limit_s = o.time_limit_s;
  options.unseen_cost_per_m = o.unseen_cost_per_m;
  options.command_delay_s = o.command_delay_s;
  options.validate("navigate --unseen-cost");
  if (!o.route) {  // a route's waypoints may sit on edges: the loop aims near them
    const NavTask task = o.line_given
                             ? givenTask(o.input, scenario, o.start, o.start_yaw_given, o.goal)
                             : findTask(scenario, o.input, o.task_id);
    const TerrainModel truth(scenario.map, world.planning);
    requireUsableTask(o.input, truth.validity(), task, options.goal_tolerance_m,
                      o.line_given ? "--start" : "--task", o.line_given ? "--goal" : "--task");
    start = task.start;
    waypoints = {task.goal};
  }
  if (o.odometry == "drifting") options.mapping.odometry = OdometryParams::drifting();
  const auto controller = makeLocalController(o, preset, setup);

  const std::string name = displayName(scenario, o.input);
  const std::string what = o.route        ? "route"
                           : o.line_given ? "start-goal"
                                          : "task " + std::to_string(o.task_id);
  out << name << " " << what << ": " << controller->name() << ", planner " << o.planner
      << ", plant " << toString(world.plant) << ", odometry " << o.odometry << "; robot "
      << setup.terrain.describeRobot() << "\n";
  if (!o.frames_dir.empty()) fs::create_directories(o.frames_dir);
  Path line{start};
  line.insert(line.end(), waypoints.begin(), waypoints.end());
  int frame = 0;
  const NavigationResult r =
      navigate(world, start, waypoints, *controller, options, [&](const NavigationSnapshot& s) {
        out << progressLine(*s.update, waypoints.size()) << "\n";
        if (o.frames_dir.empty()) return;
        std::ostringstream file;
        file << o.frames_dir << "/frame_" << std::setw(4) << std::setfill('0') << frame++ << ".png";
        std::ostringstream title;
        title << std::fixed << std::setprecision(1) << name << " " << what
              << ", t = " << s.update->time_s << " s";
        writeFigure(*s.live_map, scenario.map, line, *s.trajectory, *s.global_path, title.str(),
                    file.str());
      });
  printEvents(r.events, out);
  double control_mean = 0;
  for (double t : r.control_time_s) control_mean += t;
  if (!r.control_time_s.empty()) control_mean /= static_cast<double>(r.control_time_s.size());
  out << std::fixed << std::setprecision(2) << name << " " << what << ": " << toString(r.status)
      << ", waypoints " << r.waypoints_reached << "/" << waypoints.size() << ", path length "
      << r.path_length_m << " m, sim time " << r.sim_time_s << " s, wall time " << r.wall_time_s
      << " s (" << (r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0)
      << "x real time), control " << std::setprecision(3) << 1e3 * control_mean
      << " ms/step, replans " << r.replans << ", plan failures " << r.plan_failures
      << ", blocked steps " << r.blocked_steps << ", back-ups " << r.recoveries << ", escape steps "
      << r.escape_steps << "\n";
  if (!o.frames_dir.empty()) out << "wrote " << frame << " frames to " << o.frames_dir << "\n";

  const std::string png = o.output.empty()
                              ? "navigate_" + name + "_" +
                                    (o.route        ? "route"
                                     : o.line_given ? "start_goal"
                                                    : "task_" + std::to_string(o.task_id)) +
                                    ".png"
                              : o.output;
  writeFigure(r.final_map, scenario.map, line, r.trajectory, r.last_global_path,
              name + " " + what + ", " + controller->name() + ": " + toString(r.status), png);
  out << "wrote " << png << "\n";
  if (!o.map_output.empty()) {
    saveElevationMap(r.final_map, o.map_output);
    out << "wrote " << o.map_output << "\n";
  }
  if (!o.csv.empty()) {
    const std::string stem = (fs::path(o.csv).parent_path() / fs::path(o.csv).stem()).string();
    viz::writePathCsv(r.trajectory, o.csv);
    writeFileAtomically(stem + "_updates.csv", updatesCsv(r));
    out << "wrote " << o.csv << " and " << stem << "_updates.csv\n";
    if (world.plant == PlantKind::kBullet) {
      writeTrajectory3Csv(r.trajectory3d, stem + "_3d.csv");
      writeEventsText(r.events, stem + "_events.txt");
      out << "wrote " << stem << "_3d.csv and " << stem << "_events.txt\n";
    }
  }
}

}  // namespace terranav
