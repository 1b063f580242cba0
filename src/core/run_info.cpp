#include "terranav/core/run_info.hpp"

#include <fstream>
#include <thread>

#include <sys/utsname.h>

namespace terranav {
namespace generated {
extern const char* const kBuildRevision;
extern const char* const kBuildDiffHash;
}  // namespace generated

std::string buildRevision() { return generated::kBuildRevision; }

std::string buildId() {
  const std::string diff = generated::kBuildDiffHash;
  return buildRevision() + (diff.empty() ? "" : "+diff." + diff);
}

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

RunInfo collectRunInfo(int argc, const char* const* argv, const std::string& build_flags) {
  RunInfo info;
  for (int i = 0; i < argc; ++i) info.command += (i ? " " : "") + std::string(argv[i]);
  info.git_revision = buildId();
  info.machine = describeMachine();
  info.build_flags = build_flags;
  return info;
}

std::string RunInfo::markdown() const {
  std::string md = "- command: `" + command + "`\n- built from: `" + git_revision +
                   "`\n- machine: " + machine + "\n- build: " + build_flags + "\n";
  if (resumed >= 0) md += "- resumed: " + std::to_string(resumed) + " results from earlier runs\n";
  return md;
}

}  // namespace terranav
