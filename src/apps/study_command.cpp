// terranav study: cost-function studies from a study file (studies/README.md); `study merge`
// joins shard databases, `study report` rebuilds tables and figures from a database.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/experiments/study.hpp"

namespace terranav::apps {

namespace {

// "I/N" with 0 <= I < N.
void parseShard(const std::string& text, StudyOptions& o) {
  const std::size_t slash = text.find('/');
  TERRANAV_REQUIRE(slash != std::string::npos, "study", "--shard", "expected I/N, e.g. 0/4", text);
  o.shard_index =
      static_cast<int>(checkedInteger(text.substr(0, slash), 0, 99999, "study", "--shard"));
  o.shard_count =
      static_cast<int>(checkedInteger(text.substr(slash + 1), 1, 100000, "study", "--shard"));
  TERRANAV_REQUIRE(o.shard_index < o.shard_count, "study", "--shard",
                   "the index must be below the count", text);
}

}  // namespace

void addStudyCommand(CLI::App& app, const std::vector<std::string>& command_line) {
  struct State {
    StudyOptions options;
    std::string shard;
    bool list = false, no_resume = false, no_report = false;
    std::string merge_out, report_db, report_dir;
    std::vector<std::string> merge_in;
  };
  auto st = std::make_shared<State>();
  StudyOptions& o = st->options;
  o.source_dir = sourceDirDefault();
  CLI::App* cmd = app.add_subcommand(
      "study",
      "Run a cost-function study (studies/README.md): trials into an SQLite database, then a "
      "report with confidence intervals and paired comparisons");
  cmd->add_option("SPEC", o.spec_file, "Study file (.yaml)");
  cmd->add_option("--output", o.output_dir, "Output folder (default: results/studies/<name>)");
  cmd->add_option("--db", o.db_file,
                  "Database (default: <output>/study.db, with --shard <output>/shard_I_of_N.db)");
  addIntegerOption(*cmd, "study", "--threads", o.threads, 0, 1024, "Worker threads (0: all cores)");
  cmd->add_option("--shard", st->shard, "Run only shard I of N (trials whose index % N == I)");
  cmd->add_flag("--list", st->list, "Print the trial list and exit");
  cmd->add_flag("--no-resume", st->no_resume, "Start a fresh database");
  cmd->add_flag("--no-report", st->no_report, "Do not write the report after the run");
  addAuthorsDataOption(*cmd, o.authors_data_dir);
  cmd->add_option("--source-dir", o.source_dir,
                  "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd->require_subcommand(0, 1);

  CLI::App* merge = cmd->add_subcommand("merge", "Join shard databases of one study");
  merge->add_option("OUT", st->merge_out, "Merged database (created when missing)")->required();
  merge->add_option("INPUT", st->merge_in, "Shard databases")->required();
  merge->callback([st] { mergeStudies(st->merge_out, st->merge_in, std::cout); });

  CLI::App* report = cmd->add_subcommand("report", "Tables and figures from a study database");
  report->add_option("DB", st->report_db, "Study database")->required();
  report->add_option("--output", st->report_dir, "Output folder (default: the database's)");
  report->callback([st, command_line] {
    std::cout << reportStudy(st->report_db, st->report_dir, commandRunInfo(command_line), std::cout)
              << "\n";
  });

  cmd->callback([st, cmd, command_line] {
    if (!cmd->get_subcommands().empty()) return;
    StudyOptions options = st->options;
    TERRANAV_REQUIRE(!options.spec_file.empty(), "study", "SPEC",
                     "a study file, or the subcommand merge or report, is required", "");
    if (!st->shard.empty()) parseShard(st->shard, options);
    options.resume = !st->no_resume;
    options.report = !st->no_report;
    options.run_info = commandRunInfo(command_line);
    if (st->list)
      listStudy(options, std::cout);
    else
      runStudy(options, std::cerr);
  });
}

}  // namespace terranav::apps
