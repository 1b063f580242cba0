// terranav bench table2: the paper's closed-loop experiment on sim_world (MPPI-SR, MPPI-ST and
// DWA along the route, several seeds).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/experiments/table2.hpp"

namespace terranav::apps {

void addBenchTable2Command(CLI::App& app, const std::vector<std::string>& command_line) {
  auto o = std::make_shared<Table2Options>();
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "table2",
      "The paper's Table 2: MPPI-SR, MPPI-ST and DWA along the sim_world route in the "
      "closed loop, several seeds");
  cmd->add_option("--output", o->output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--methods", o->methods, "Methods (default all): mppi_sr mppi_st dwa");
  cmd->add_option("--references", o->references,
                  "References (default both): route (the paper's line to the next waypoint), "
                  "global (Theta* on the live map)");
  addIntegerOption(*cmd, "bench table2", "--seeds", o->seeds, 1, 1000, "Seeds per method");
  addIntegerOption(*cmd, "bench table2", "--seed", o->seed, 0, kMaxSeed, "Base seed");
  cmd->add_option("--plant", o->plant, "kinematic or bullet")->capture_default_str();
  cmd->add_option("--time-limit", o->time_limit_s, "Simulated seconds per run")
      ->capture_default_str();
  cmd->add_option("--command-delay", o->command_delay,
                  "Time each command takes to reach the robot: none, paper (MPPI-SR 21 ms, "
                  "MPPI-ST 90 ms: the paper's step times; DWA none), or seconds in [0, 0.1)")
      ->capture_default_str();
  addResumableBenchTail(*cmd, o, command_line, [](const Table2Options& options, std::ostream& out) {
    runTable2(options, out);
  });
}

}  // namespace terranav::apps
