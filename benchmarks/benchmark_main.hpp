#pragma once
// The main() of every benchmark program: the run's provenance (command, git revision, machine,
// build flags, as on every result), then Google Benchmark's usual steps.

#include <cstdio>
#include <functional>

#include <benchmark/benchmark.h>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What a program adds around the standard run; every part is optional.
struct BenchmarkMainHooks {
  std::function<void()> register_benchmarks;         ///< after Initialize (dynamic registration)
  benchmark::BenchmarkReporter* reporter = nullptr;  ///< default: the console reporter
  std::function<void()> after;                       ///< derived figures, once all have run
};

/// Counter of seconds per item when every iteration handles `items_per_iteration` items
/// (Google Benchmark prints it with a unit, e.g. 4.5ms).
inline benchmark::Counter secondsPerItem(double items_per_iteration) {
  return benchmark::Counter(items_per_iteration, benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
}

inline int benchmarkMain(int argc, char** argv, const BenchmarkMainHooks& hooks = {}) {
  std::printf("%s", collectRunInfo(argc, argv, TERRANAV_BUILD_FLAGS).markdown().c_str());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (hooks.register_benchmarks) hooks.register_benchmarks();
  benchmark::RunSpecifiedBenchmarks(hooks.reporter);
  benchmark::Shutdown();
  if (hooks.after) hooks.after();
  return 0;
}

}  // namespace terranav
