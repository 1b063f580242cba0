// terranav: command-line entry point. Subcommands register in commands.hpp.

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_common.hpp"
#include "commands.hpp"

int main(int argc, char** argv) {
  // Every argument as given, for the provenance of results; the program by its name only, so
  // the same command reads the same from any folder.
  std::vector<std::string> command_line(argv, argv + argc);
  if (!command_line.empty()) command_line[0] = std::filesystem::path(argv[0]).filename().string();
  CLI::App app{"Navigation over uneven terrain on 2.5D elevation maps.", "terranav"};
  app.require_subcommand(1);
  terranav::apps::addBudgetOption(app);
  terranav::apps::addRenderCommand(app);
  terranav::apps::addAnalyzeCommand(app);
  terranav::apps::addFollowCommand(app);
  terranav::apps::addSimCommand(app);
  terranav::apps::addNavigateCommand(app);
  terranav::apps::addBenchTable1Command(app, command_line);
  terranav::apps::addBenchTable2Command(app, command_line);
  terranav::apps::addBenchVariantsCommand(app, command_line);
  terranav::apps::addBenchPhysicsCommand(app, command_line);
  terranav::apps::addStudyCommand(app, command_line);
  terranav::apps::addPlanCommand(app);
  terranav::apps::addMapCommand(app, command_line);
  terranav::apps::addFuseCommand(app, command_line);
  terranav::apps::addBenchOmplCommand(app, command_line);
  terranav::apps::addBenchMappingCommand(app, command_line);
  return terranav::apps::runApp(app, argc, argv);
}
