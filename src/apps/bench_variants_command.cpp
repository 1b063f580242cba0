// terranav bench variants: randomised variants of the Table 1 maps, MPPI with the straight-line
// and the global-path reference.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/experiments/map_variants.hpp"

namespace terranav::apps {

void addBenchVariantsCommand(CLI::App& app, const std::vector<std::string>& command_line) {
  auto o = std::make_shared<MapVariantsOptions>();
  o->source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "variants",
      "Randomised cone, ramp and pits maps: MPPI with the straight line and with a Theta* path");
  cmd->add_option("--output", o->output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--families", o->families, "Families (default all): cone ramp pits");
  addIntegerOption(*cmd, "bench variants", "--variants", o->variants, 1, 1000, "Maps per family");
  addIntegerOption(*cmd, "bench variants", "--tasks", o->tasks, 1, 1000, "Tasks per map");
  cmd->add_option("--methods", o->methods, "Table 1 methods (default: SR+ ST+)");
  addIntegerOption(*cmd, "bench variants", "--seed", o->seed, 0, kMaxSeed,
                   "Seed of the maps, tasks and MPPI");
  addIntegerOption(*cmd, "bench variants", "--threads", o->threads, 0, 1024,
                   "Worker threads (0: all cores)");
  addResumableBenchTail(
      *cmd, o, command_line,
      [](const MapVariantsOptions& options, std::ostream& out) { runMapVariants(options, out); });
}

}  // namespace terranav::apps
