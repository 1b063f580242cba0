#pragma once
// Work in forked child processes, so that a crash of a library it calls (OMPL 1.5.2's AIT* can
// abort on an assertion, ABIT* can segfault) ends only the child, and external programs run
// by an argument vector (no shell). Children die with their parent.

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace terranav {

/// A run-time failure that is not the input's fault (a planner crashed); the CLI prints it and
/// exits with 1.
struct RunFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Collapses a message to one line (newlines become "; ", trailing ones are dropped).
std::string oneLine(const std::string& message);

/// How a function run in a forked child process ended.
struct ChildOutcome {
  std::string output;   ///< what the function returned (complete only when failure is empty)
  std::string failure;  ///< "" after a normal end, else "killed by signal N" or "exit code N"
};

/// Runs `work` in a forked child and returns its result text through a pipe. The child is
/// killed when the parent dies (PR_SET_PDEATHSIG). An exception escaping `work` is printed as
/// one line "terranav: <message>" on stderr by the child, which exits with 3.
ChildOutcome runInChildProcess(const std::function<std::string()>& work);

/// Runs `argv[0]` (searched in PATH) with the arguments `argv` and its stdout and stderr in
/// `output_file`; returns its exit code, 127 when it cannot be started, 128 + N when killed by
/// signal N. The program dies with this process.
int runProgram(const std::vector<std::string>& argv, const std::string& output_file);

/// Fault injection for the tests of the crash handling in `plan` and `bench ompl`: aborts the
/// process when $TERRANAV_ABORT_IN_PLANNER names this planner.
void abortIfRequestedFor(const std::string& planner);

}  // namespace terranav
