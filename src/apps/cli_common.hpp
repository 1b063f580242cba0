#pragma once
// Helpers shared by the subcommands: common options, input loading, the error policy
// (one line "terranav: <message>" on stderr, exit code 2 for bad input, 1 for a component that
// failed at run time) and progress printing.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <iosfwd>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "terranav/core/checked.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/core/statistics.hpp"
#include "terranav/experiments/child_process.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/navigation/scenario.hpp"

namespace terranav::apps {

/// Exit code for bad input, bad options and failed file operations.
constexpr int kExitInputError = 2;
/// Exit code when a component failed at run time (e.g. a planner crashed), see RunFailure.
constexpr int kExitRunFailure = 1;

// Shared with the experiments layer, which runs what the commands parse.
using terranav::displayName;
using terranav::findTask;
using terranav::loadInput;
using terranav::nearestRank;
using terranav::oneLine;
using terranav::RunFailure;

/// Adds the positional MAP_OR_SCENARIO argument (a .yaml scenario or a .xml/.asc/.png map).
CLI::Option* addInputArgument(CLI::App& command, std::string& path);

/// Adds --authors-data DIR, defaulting to defaultAuthorsDataDir() (may be empty).
CLI::Option* addAuthorsDataOption(CLI::App& command, std::string& dir);

/// Adds an integer option (count, id, size, seed) read as text and converted by checkedInteger:
/// values outside [lo, hi], fractions and NaN are InputErrors naming `command` and the option,
/// never wrapped or truncated. `target` keeps its value when the option is absent.
template <typename I>
CLI::Option* addIntegerOption(CLI::App& cmd, const std::string& command, const std::string& name,
                              I& target, long long lo, long long hi, const std::string& help) {
  const std::string key = name.substr(0, name.find(','));
  return cmd
      .add_option_function<std::string>(
          name,
          [&target, command, key, lo, hi](const std::string& text) {
            target = static_cast<I>(checkedInteger(text, lo, hi, command, key));
          },
          help + " (" + std::to_string(lo) + " to " + std::to_string(hi) + ")")
      ->default_str(std::to_string(target))
      ->type_name("N");
}

/// Largest seed accepted by the commands (seeds are non-negative; the OMPL seed is 32-bit).
constexpr long long kMaxSeed = 4294967295LL;

/// Parses comma-separated numbers ("1,2.5,-3"); InputError (naming command, option, text and
/// `expected`) unless every item is a number and their count is one of `counts`.
std::vector<double> parseNumberList(const std::string& text, const std::string& command,
                                    const char* option, std::initializer_list<std::size_t> counts,
                                    const std::string& expected);

/// Parses "x,y" or "x,y,yaw" (metres, radians; the yaw wrapped into (-pi, pi]); InputError
/// names the command, option and text.
Pose2 parsePose(const std::string& text, const std::string& command, const char* option,
                bool& yaw_given);

/// --start and --goal of a command that also takes a task: false when neither is given; both
/// parsed (x,y[,yaw]) when both are; InputError naming the command when only one is.
bool parseStartAndGoal(const std::string& start_text, const std::string& goal_text,
                       const std::string& command, Pose2& start, bool& start_yaw_given,
                       Pose2& goal);

/// Repository root for scenarios/ and for the git revision of results: $TERRANAV_SOURCE_DIR,
/// else the working directory.
std::string sourceDirDefault();

/// Provenance for a command's results: the full command line `args`, the revision this program
/// was built from, the machine and how it was compiled.
RunInfo commandRunInfo(const std::vector<std::string>& args);

/// Prints "terranav: <message>" as one line on stderr.
void printError(const std::string& message);

/// "<command> <input>" of the parsed command line, for errors no layer named.
std::string commandContext(const CLI::App& app);

/// Adds the program-wide --budget KEY=N,... option (SizeBudget) to the top-level app.
void addBudgetOption(CLI::App& app);

/// Parses and runs the app with the error policy above; returns the process exit code.
int runApp(CLI::App& app, int argc, char** argv);

/// The `bench` group of subcommands, created by the first command that needs it.
CLI::App* benchGroup(CLI::App& app);

/// The tail every resumable experiment command shares: --no-resume and --source-dir on `cmd`,
/// and a callback that runs `run(options, std::cout)` on a copy of `*o` with `resume` and
/// `run_info` (the command line's provenance) set. Options needs fields source_dir, resume and
/// run_info.
template <typename Options, typename Run>
void addResumableBenchTail(CLI::App& cmd, const std::shared_ptr<Options>& o,
                           const std::vector<std::string>& command_line, Run run) {
  auto no_resume = std::make_shared<bool>(false);
  cmd.add_flag("--no-resume", *no_resume, "Recompute runs already in <output>/.runs");
  cmd.add_option("--source-dir", o->source_dir,
                 "Repository root holding scenarios/ (default: $TERRANAV_SOURCE_DIR or .)");
  cmd.callback([o, no_resume, command_line, run] {
    Options options = *o;
    options.resume = !*no_resume;
    options.run_info = commandRunInfo(command_line);
    run(options, std::cout);
  });
}

/// Prints "<label>: k/n" on a stream each time another tenth of the work is done (and at the
/// end), for long loops such as benchmark trials.
class ProgressPrinter {
 public:
  /// `total` items; nothing is printed when total <= 0.
  ProgressPrinter(std::ostream& out, std::string label, long total);
  /// Reports that `done` items are finished (monotone).
  void update(long done);

 private:
  std::ostream& out_;
  std::string label_;
  long total_;
  long next_tenth_ = 1;
  long last_printed_ = 0;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace terranav::apps
