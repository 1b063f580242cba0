#pragma once
// OMPL benchmark logs in the format ompl_benchmark_statistics reads.

#include <string>

#include <ompl/tools/benchmark/Benchmark.h>

namespace terranav {

/// The benchmark's results in OMPL's .log format with a correct first line "OMPL version
/// 1.5.2" (Debian's OMPL_VERSION is empty, so saveResultsToStream alone writes "OMPL version ").
std::string benchmarkLogText(const ompl::tools::Benchmark& benchmark);

}  // namespace terranav
