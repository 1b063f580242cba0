// terranav follow: one task of a scenario with an MPPI controller preset, rendered as a figure.

#include <iomanip>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/costs/terrain_model.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/navigation/path_follower.hpp"
#include "terranav/navigation/run_setup.hpp"
#include "terranav/planners/local/controller_preset.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav::apps {

namespace {

struct FollowCommandOptions {
  std::string input;
  std::string authors_data;
  std::string controller;
  std::string source_dir;
  std::string output;
  std::string csv;
  int task_id = 0;
  std::uint64_t seed = 1;
};

/// The preset: --controller (file or name), else the scenario's, else authors_sr.
std::string resolvePreset(const FollowCommandOptions& o, const Scenario& scenario) {
  if (o.controller.empty() && !scenario.controller_file.empty()) return scenario.controller_file;
  return controllerPresetPath(o.controller.empty() ? "authors_sr" : o.controller, o.source_dir,
                              "follow", "--controller");
}

void runFollow(const FollowCommandOptions& o) {
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const NavTask* task = &findTask(scenario, o.input, o.task_id);
  const ControllerPreset preset = loadControllerPreset(resolvePreset(o, scenario));
  const ControllerSetup setup = resolveController(preset, scenario.robot);
  const TerrainModel terrain(scenario.map, setup.terrain);
  const TrajectoryCost cost(terrain.costModel());
  MppiParams params = setup.mppi;
  params.seed = o.seed;
  MppiController controller(cost, params);
  // Safety is judged with the scenario's robot and the paper's analysis, whatever the preset.
  TerrainSetup safety_setup;
  safety_setup.robot = scenario.robot;
  const TerrainModel safety(scenario.map, safety_setup);
  const FollowResult r = followTask(controller, safety.validity(), *task);
  std::cout << "robot: " << setup.terrain.describeRobot() << "\n";

  double control_mean = 0;
  for (double t : r.control_time_s) control_mean += t;
  if (!r.control_time_s.empty()) control_mean /= static_cast<double>(r.control_time_s.size());
  std::cout << std::fixed << std::setprecision(3) << displayName(scenario, o.input) << " task "
            << task->id << " with " << preset.name << ": " << toString(r.status)
            << (r.reached ? (r.safe ? " (safe)"
                                    : " (unsafe poses: " + std::to_string(r.unsafe_poses) +
                                          ", first " + r.first_fault + ")")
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
  figure.drawMask(safety.layers().traversable, 0, untraversable);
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
  std::cout << "wrote " << png << "\n";
  if (!o.csv.empty()) {
    viz::writePathCsv(r.trajectory, o.csv);
    std::cout << "wrote " << o.csv << "\n";
  }
}

}  // namespace

void addFollowCommand(CLI::App& app) {
  auto o = std::make_shared<FollowCommandOptions>();
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = app.add_subcommand(
      "follow", "Run one task with the MPPI path follower (authors' protocol) and render it");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->add_option("--task", o->task_id, "Task id")->required();
  cmd->add_option("--controller", o->controller,
                  "Controller preset file or name in scenarios/controllers (default: the "
                  "scenario's, else authors_sr)");
  cmd->add_option("--seed", o->seed, "Noise seed")->capture_default_str();
  cmd->add_option("--output,-o", o->output, "PNG file (default: follow_<name>_task_<N>.png)");
  cmd->add_option("--csv", o->csv, "Also write the trajectory as CSV (x,y,yaw)");
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([o] { runFollow(*o); });
}

}  // namespace terranav::apps
