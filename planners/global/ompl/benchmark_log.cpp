#include "terranav/planners/global/ompl/benchmark_log.hpp"

#include <algorithm>
#include <sstream>

#include <ompl/config.h>

namespace terranav {

std::string benchmarkLogText(const ompl::tools::Benchmark& benchmark) {
  std::ostringstream log;
  benchmark.saveResultsToStream(log);
  const std::string text = log.str();
  const std::string version = "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                              std::to_string(OMPL_MINOR_VERSION) + "." +
                              std::to_string(OMPL_PATCH_VERSION);
  return version + text.substr(std::min(text.find('\n'), text.size()));
}

}  // namespace terranav
