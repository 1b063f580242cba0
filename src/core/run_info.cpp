#include "terranav/core/run_info.hpp"

#include <cstdio>
#include <fstream>
#include <thread>

#include <sys/utsname.h>

namespace terranav {
namespace {

std::string firstLineOf(const std::string& shell_command) {
  std::string out;
  if (FILE* pipe = ::popen(shell_command.c_str(), "r")) {
    char buffer[256];
    if (std::fgets(buffer, sizeof buffer, pipe)) out = buffer;
    ::pclose(pipe);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string shellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

std::string describeMachine() {
  std::string cpu = "unknown CPU";
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  std::string os = "unknown OS";
  struct utsname name {};
  if (::uname(&name) == 0) os = std::string(name.sysname) + " " + name.release;
  return cpu + " x " + std::to_string(std::thread::hardware_concurrency()) + " cores, " + os;
}

RunInfo collectRunInfo(int argc, const char* const* argv, const std::string& source_dir,
                       const std::string& build_flags) {
  RunInfo info;
  for (int i = 0; i < argc; ++i) info.command += (i ? " " : "") + std::string(argv[i]);
  info.git_revision = firstLineOf("git -C " + shellQuote(source_dir) +
                                  " describe --always --dirty --abbrev=12 2>/dev/null");
  if (info.git_revision.empty()) info.git_revision = "unknown";
  info.machine = describeMachine();
  info.build_flags = build_flags;
  return info;
}

std::string RunInfo::markdown() const {
  return "- command: `" + command + "`\n- git revision: `" + git_revision +
         "`\n- machine: " + machine + "\n- build: " + build_flags + "\n";
}

}  // namespace terranav
