// terranav bench table1: the paper's Table 1 experiment (MPPI with the Slope-Roughness and
// Slope-Traversability cost functions on the authors' maps and their procedural versions).

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/navigation/table1.hpp"

namespace terranav::apps {

namespace {}  // namespace

void addBenchTable1Command(CLI::App& app) {
  struct State {
    Table1Options options;
    bool no_resume = false;
    bool no_figures = false;
  };
  auto state = std::make_shared<State>();
  state->options.source_dir = sourceDirDefault();
  CLI::App* cmd = benchGroup(app)->add_subcommand(
      "table1", "Reproduce the paper's Table 1: MPPI SR/ST on the authors' and procedural maps");
  addAuthorsDataOption(*cmd, state->options.authors_data_dir);
  cmd->add_option("--maps", state->options.maps,
                  "Map ids, comma separated: " + io::joined(table1MapIds(), ",") +
                      " (default: all available)")
      ->delimiter(',');
  cmd->add_option(
         "--methods", state->options.methods,
         "Method ids, comma separated: " + io::joined(table1MethodIds(), ",") + " (default: all)")
      ->delimiter(',');
  cmd->add_option("--tasks", state->options.tasks, "Run only the first N tasks of each map");
  cmd->add_option("--threads", state->options.threads, "Worker threads (default: all cores)");
  cmd->add_option("--seed", state->options.seed, "Base seed (per task: deriveSeed)");
  cmd->add_option("--output", state->options.output_dir, "Output folder")->capture_default_str();
  cmd->add_option("--source-dir", state->options.source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->add_flag("--no-resume", state->no_resume, "Recompute tasks already in <output>/.runs");
  cmd->add_flag("--no-figures", state->no_figures, "Do not write the PNG figures");
  cmd->callback([state] {
    Table1Options o = state->options;
    o.resume = !state->no_resume;
    o.figures = !state->no_figures;
    // The canonical command line of this run, for the table's header.
    std::vector<std::string> args = {"terranav", "bench", "table1"};
    if (!o.maps.empty()) args.insert(args.end(), {"--maps", io::joined(o.maps, ",")});
    if (!o.methods.empty()) args.insert(args.end(), {"--methods", io::joined(o.methods, ",")});
    if (o.tasks > 0) args.insert(args.end(), {"--tasks", std::to_string(o.tasks)});
    args.insert(args.end(), {"--seed", std::to_string(o.seed), "--output", o.output_dir});
    o.run_info = commandRunInfo(args, o.source_dir);
    const Table1Summary s = runTable1(o, std::cerr);
    std::cout << s.markdown;
  });
}

}  // namespace terranav::apps
