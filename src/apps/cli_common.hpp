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
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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

/// Parses comma-separated numbers ("1,2.5,-3"); InputError (naming command, option, text and
/// `expected`) unless every item is a number and their count is one of `counts`.
std::vector<double> parseNumberList(const std::string& text, const std::string& command,
                                    const char* option, std::initializer_list<std::size_t> counts,
                                    const std::string& expected);

/// Parses "x,y" or "x,y,yaw" (metres, radians); InputError names the command, option and text.
Pose2 parsePose(const std::string& text, const std::string& command, const char* option,
                bool& yaw_given);

/// Repository root for scenarios/ and for the git revision of results: $TERRANAV_SOURCE_DIR,
/// else the working directory.
std::string sourceDirDefault();

/// Provenance for a command's results: the full command line `args`, the revision this program
/// was built from, the machine and how it was compiled.
RunInfo commandRunInfo(const std::vector<std::string>& args);

/// Prints "terranav: <message>" as one line on stderr.
void printError(const std::string& message);

/// Parses and runs the app with the error policy above; returns the process exit code.
int runApp(CLI::App& app, int argc, char** argv);

/// The `bench` group of subcommands, created by the first command that needs it.
CLI::App* benchGroup(CLI::App& app);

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
