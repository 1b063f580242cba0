#include "terranav/experiments/follow_run.hpp"

#include <filesystem>
#include <iomanip>
#include <memory>
#include <ostream>
#include <string>

#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_cost_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/navigation/path_follower.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {
namespace {

/// A preset path: an existing file, else <source>/scenarios/controllers/<name>.yaml.
std::string resolvePreset(const FollowRunOptions& o, const Scenario& scenario) {
  if (o.controller.empty()) {
    if (!scenario.controller_file.empty()) return scenario.controller_file;
    return o.source_dir + "/scenarios/controllers/authors_sr.yaml";
  }
  if (std::filesystem::exists(o.controller)) return o.controller;
  const std::string named = o.source_dir + "/scenarios/controllers/" + o.controller + ".yaml";
  TERRANAV_REQUIRE(std::filesystem::exists(named), "follow", "--controller",
                   "neither a file nor a preset in " + o.source_dir + "/scenarios/controllers",
                   o.controller);
  return named;
}

}  // namespace

void runFollow(const FollowRunOptions& o, std::ostream& out) {
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const NavTask* task = &findTask(scenario, o.input, o.task_id);
  const ControllerPreset preset = loadControllerPreset(resolvePreset(o, scenario));
  const TerrainLayers layers = analyzeTerrain(scenario.map, preset.terrain);
  const TerrainLayers safety_layers = analyzeTerrain(scenario.map, {});
  const TerrainCostModel terrain(scenario.map, layers, preset.costs);
  const TrajectoryCost cost(terrain);
  MppiParams params = preset.mppi;
  params.seed = o.seed;
  MppiController controller(cost, params);
  const PoseValidity validity(scenario.map, safety_layers, RobotParams{});
  const FollowResult r = followTask(controller, validity, *task);

  double control_mean = 0;
  for (double t : r.control_time_s) control_mean += t;
  if (!r.control_time_s.empty()) control_mean /= static_cast<double>(r.control_time_s.size());
  out << std::fixed << std::setprecision(3) << displayName(scenario, o.input) << " task "
      << task->id << " with " << preset.name << ": " << toString(r.status)
      << (r.reached ? (r.safe ? " (safe)"
                              : " (unsafe poses: " + std::to_string(r.unsafe_poses) + ", first " +
                                    r.first_fault + ")")
                    : "")
      << ", steps " << r.steps << ", sim time " << r.sim_time_s << " s, path length "
      << r.path_length_m << " m, final distance " << r.final_distance_m
      << " m, all-collision steps " << r.all_collision_steps << ", control time "
      << control_mean * 1e3 << " ms/step\n";

  const std::string png = o.output.empty() ? "follow_" + displayName(scenario, o.input) + "_task_" +
                                                 std::to_string(task->id) + ".png"
                                           : o.output;
  viz::LayerFigureSpec spec;
  spec.title = displayName(scenario, o.input) + ", task " + std::to_string(task->id) + ", " +
               preset.name + ": " + toString(r.status);
  spec.colour_bar_label = "elevation [m]";
  viz::Figure figure = viz::elevationFigure(scenario.map, spec);
  const viz::Rgba untraversable{0.35, 0.0, 0.45, 0.45};
  figure.drawMask(safety_layers.traversable, 0, untraversable);
  figure.addLegendEntry("untraversable", untraversable);
  viz::LineStyle straight;
  straight.colour = {0.2, 0.2, 0.2, 0.8};
  straight.dashed = true;
  straight.width_px = 1.5;
  figure.drawPath({task->start, task->goal}, straight);
  figure.addLegendEntry("start-goal line", straight);
  viz::LineStyle traj;
  traj.colour = {0.85, 0.1, 0.1, 1.0};
  figure.drawPath(r.trajectory, traj);
  figure.addLegendEntry("trajectory", traj);
  viz::drawTasks(figure, {*task});
  figure.writePng(png);
  out << "wrote " << png << "\n";
  if (!o.csv.empty()) {
    viz::writePathCsv(r.trajectory, o.csv);
    out << "wrote " << o.csv << "\n";
  }
}

}  // namespace terranav
