// Child processes: results come back through the pipe, a crash is a failure value, external
// programs run from an argument vector without a shell.

#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/experiments/child_process.hpp"

namespace terranav {
namespace {

TEST(ChildProcessTest, ReturnsTheChildsTextOrHowItDied) {
  const ChildOutcome ok = runInChildProcess([] { return std::string("result"); });
  EXPECT_EQ(ok.failure, "");
  EXPECT_EQ(ok.output, "result");
  const ChildOutcome crashed = runInChildProcess([]() -> std::string { std::abort(); });
  EXPECT_EQ(crashed.failure, "killed by signal " + std::to_string(SIGABRT));
}

TEST(ChildProcessTest, RunProgramTakesArgumentsVerbatim) {
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("terranav_run_program_" + std::to_string(::getpid()) + ".txt"))
                              .string();
  EXPECT_EQ(runProgram({"echo", "a b", "'c'", "$HOME"}, out), 0);
  EXPECT_EQ(readFile(out), "a b 'c' $HOME\n");
  EXPECT_EQ(runProgram({"false"}, out), 1);
  EXPECT_EQ(runProgram({"terranav-no-such-program"}, out), 127);
  std::filesystem::remove(out);
}

TEST(ChildProcessTest, OneLineJoinsLines) { EXPECT_EQ(oneLine("a\nb\r\n\n"), "a; b"); }

}  // namespace
}  // namespace terranav
