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
#include "terranav/navigation/scenario.hpp"

namespace terranav::apps {

/// Exit code for bad input, bad options and failed file operations.
constexpr int kExitInputError = 2;
/// Exit code when a component failed at run time (e.g. a planner crashed), see RunFailure.
constexpr int kExitRunFailure = 1;

/// A run-time failure that is not the input's fault; runApp prints it and exits with 1.
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Adds the positional MAP_OR_SCENARIO argument (a .yaml scenario or a .xml/.asc/.png map).
CLI::Option* addInputArgument(CLI::App& command, std::string& path);

/// Adds --authors-data DIR, defaulting to defaultAuthorsDataDir() (may be empty).
CLI::Option* addAuthorsDataOption(CLI::App& command, std::string& dir);

/// Loads a scenario or a bare map; throws InputError naming the file and the option it came
/// from when it is missing.
Scenario loadInput(const std::string& path, const std::string& authors_data_dir,
                   const std::string& option = "MAP_OR_SCENARIO");

/// Parses comma-separated numbers ("1,2.5,-3"); InputError (naming command, option, text and
/// `expected`) unless every item is a number and their count is one of `counts`.
std::vector<double> parseNumberList(const std::string& text, const std::string& command,
                                    const char* option, std::initializer_list<std::size_t> counts,
                                    const std::string& expected);

/// Parses "x,y" or "x,y,yaw" (metres, radians); InputError names the command, option and text.
Pose2 parsePose(const std::string& text, const std::string& command, const char* option,
                bool& yaw_given);

/// The scenario's task with this id; InputError naming the input and --task otherwise.
const NavTask& findTask(const Scenario& scenario, const std::string& input, int task_id);

/// Value at quantile q (0..1] of ascending `sorted` values by the nearest-rank rule; `sorted`
/// must not be empty.
template <typename T>
double nearestRank(const std::vector<T>& sorted, double q) {
  const auto k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return static_cast<double>(sorted[std::clamp<std::size_t>(k, 1, sorted.size()) - 1]);
}

/// Repository root for scenarios/ and for the git revision of results: $TERRANAV_SOURCE_DIR,
/// else the working directory.
std::string sourceDirDefault();

/// Provenance for a command's results: its canonical command line `args`, the git revision of
/// source_dir, the machine and how this program was compiled.
RunInfo commandRunInfo(const std::vector<std::string>& args, const std::string& source_dir);

/// A display name for a loaded input: the scenario name, else the file name without folder.
std::string displayName(const Scenario& scenario, const std::string& path);

/// Collapses a message to one line (newlines become "; ").
std::string oneLine(const std::string& message);

/// Prints "terranav: <message>" as one line on stderr.
void printError(const std::string& message);

/// How a function run in a forked child process ended.
struct ChildOutcome {
  std::string output;   ///< what the function returned (complete only when failure is empty)
  std::string failure;  ///< "" after a normal end, else "killed by signal N" or "exit code N"
};

/// Runs `work` in a forked child and returns its result text through a pipe, so that a crash
/// of a library it calls (OMPL's planners can abort or segfault) ends only the child. An
/// exception escaping `work` is printed as one error line by the child, which exits with 3.
ChildOutcome runInChildProcess(const std::function<std::string()>& work);

/// Fault injection for the tests of the crash handling in `plan` and `bench ompl`: aborts the
/// process when $TERRANAV_ABORT_IN_PLANNER names this planner.
void abortIfRequestedFor(const std::string& planner);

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
