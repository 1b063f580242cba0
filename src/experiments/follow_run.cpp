#include "terranav/experiments/follow_run.hpp"

#include "follower_setup.hpp"

#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <string>

#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/experiments/plant_output.hpp"
#include "terranav/navigation/path_follower.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

}  // namespace

void runFollow(const FollowRunOptions& o, std::ostream& out) {
  if (!o.output.empty()) viz::requirePngPath(o.output, "follow", "--output");
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const PlantKind kind = parsePlantKind(o.plant, "follow", "--plant");
  const auto f = makeFollowerSetup(scenario, o.controller, o.source_dir, o.seed, "follow");
  const ControllerPreset& preset = f->preset;
  const ControllerSetup& setup = f->setup;
  const TerrainModel& safety = *f->safety;
  const NavTask task = o.line_given
                           ? givenTask(o.input, scenario, o.start, o.start_yaw_given, o.goal)
                           : findTask(scenario, o.input, o.task_id);
  requireUsableTask(o.input, safety.validity(), task, FollowOptions{}.goal_tolerance_m,
                    o.line_given ? "--start" : "--task", o.line_given ? "--goal" : "--task");
  const std::string what = o.line_given ? "start-goal" : "task " + std::to_string(task.id);
  const auto plant = makePlant(kind, {&scenario.map, &scenario.solids, &scenario.robot},
                               f->controller->params().limits, task.start, FollowOptions{}.dt);
  const FollowResult r = followTask(*f->controller, safety.validity(), task, *plant);
  out << "robot: " << setup.terrain.describeRobot() << ", plant: " << toString(kind) << "\n";
  printEvents(r.events, out);

  double control_mean = 0;
  for (double t : r.control_time_s) control_mean += t;
  if (!r.control_time_s.empty()) control_mean /= static_cast<double>(r.control_time_s.size());
  out << std::fixed << std::setprecision(3) << displayName(scenario, o.input) << " " << what
      << " with " << preset.name << ": " << toString(r.status)
      << (r.reached ? (r.safe ? " (safe)"
                              : " (unsafe poses: " + std::to_string(r.unsafe_poses) + ", first " +
                                    r.first_fault + ")")
                    : "")
      << ", steps " << r.steps << ", sim time " << r.sim_time_s << " s, path length "
      << r.path_length_m << " m, final distance " << r.final_distance_m
      << " m, all-collision steps " << r.all_collision_steps << ", control time "
      << control_mean * 1e3 << " ms/step\n";

  const std::string png =
      o.output.empty()
          ? "follow_" + displayName(scenario, o.input) + "_" +
                (o.line_given ? "start_goal" : "task_" + std::to_string(task.id)) + ".png"
          : o.output;
  viz::LayerFigureSpec spec;
  spec.title =
      displayName(scenario, o.input) + ", " + what + ", " + preset.name + ": " + toString(r.status);
  spec.colour_bar_label = "elevation [m]";
  viz::Figure figure = viz::elevationFigure(scenario.map, spec);
  const viz::Rgba untraversable{0.35, 0.0, 0.45, 0.45};
  figure.drawMask(safety.layers().traversable, 0, untraversable);
  figure.addLegendEntry("untraversable", untraversable);
  viz::LineStyle straight;
  straight.colour = {0.2, 0.2, 0.2, 0.8};
  straight.dashed = true;
  straight.width_px = 1.5;
  figure.drawPath({task.start, task.goal}, straight);
  figure.addLegendEntry("start-goal line", straight);
  viz::LineStyle traj;
  traj.colour = {0.85, 0.1, 0.1, 1.0};
  figure.drawPath(r.trajectory, traj);
  figure.addLegendEntry("trajectory", traj);
  viz::drawTasks(figure, {task});
  figure.writePng(png);
  out << "wrote " << png << "\n";
  if (!o.csv.empty()) {
    viz::writePathCsv(r.trajectory, o.csv);
    out << "wrote " << o.csv << "\n";
    if (kind == PlantKind::kBullet) {
      const std::string stem = (fs::path(o.csv).parent_path() / fs::path(o.csv).stem()).string();
      writeTrajectory3Csv(r.trajectory3d, stem + "_3d.csv");
      writeEventsText(r.events, stem + "_events.txt");
      out << "wrote " << stem << "_3d.csv and " << stem << "_events.txt\n";
    }
  }
}

}  // namespace terranav
