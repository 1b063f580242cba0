// terranav sim: a task, the route or a given path of a scenario on the Bullet (or kinematic)
// plant, with its physical events, trajectory and figure.

#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/experiments/sim_run.hpp"

namespace terranav::apps {

void addSimCommand(CLI::App& app) {
  auto o = std::make_shared<SimRunOptions>();
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Drive a task, the route or a path in Bullet and report tip-over, slides, stalls");
  addInputArgument(*cmd, o->input);
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->add_option("--task", o->task_id, "Task id (MPPI)");
  cmd->add_flag("--route", o->route, "Every task of the scenario in order (MPPI)");
  cmd->add_option("--path", o->path_file, "CSV polyline x,y[,yaw] for the path tracker");
  cmd->add_option("--controller", o->controller,
                  "Controller preset file or name (default: the scenario's, else authors_sr)");
  cmd->add_option("--plant", o->plant, "bullet or kinematic")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Noise seed")->capture_default_str();
  cmd->add_option("--output,-o", o->output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--source-dir", o->source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->callback([o] { runSim(*o, std::cout); });
}

}  // namespace terranav::apps
