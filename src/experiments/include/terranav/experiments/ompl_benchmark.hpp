#pragma once
// `terranav bench ompl`: ompl::tools::Benchmark over the authors' three maps and the simulation
// world with every registered planner (A*, Theta* and Lazy Theta* included, as OMPL planners),
// all on one validity predicate and one cost objective. Per (map, query) experiment one forked
// process runs two benchmarks (grid planners once: they are deterministic; sampling planners
// `runs` times) and writes OMPL .log files; the forks all start from the same OMPL seed state
// (set once in the parent, before any planner exists), so results do not depend on the order of
// experiments. The planner and run in progress are recorded, so when a planner kills its
// process it is named, dropped from that experiment and counted as crashed, and the other
// planners run again.
// Resume: a finished experiment's rows are kept in the result store <output>/.runs/ (job key
// <map>_q<query>_<group>, fingerprint over the build, the scenario, robot and map contents,
// the query and the options) and reused while its log exists.
// Output folder: logs/*.log (OMPL format, loaded by ompl_benchmark_statistics into
// benchmark.db when the tool is installed), runs.tsv (every run's recomputed metrics),
// summary_<map>.md (success %, median time, cost, length, relative to Theta*), one PNG per
// map with each planner's first path (paths_<map>.png) and one with each planner's median cost
// relative to Theta* as a bar chart (costs_<map>.png).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What to benchmark and where to write it.
struct OmplBenchmarkOptions {
  std::vector<std::string>
      scenarios;                 ///< scenario or map files; empty = authors_map_1..3, sim_world
  std::string authors_data;      ///< the authors' folder for "authors:" references
  std::string source_dir = ".";  ///< repository root holding scenarios/
  std::string output_dir = "results/ompl";
  std::vector<std::string> planners;  ///< empty = every registered planner
  std::string objective = "terrain";
  int queries = 5;
  int runs = 3;  ///< about 0.6 min per query here (13 sampling planners at 1 s)
  double time_limit_s = 1.0;
  std::uint32_t seed = 1;
  std::string costs;   ///< controller preset (file or name) for the costs; "" = built-in
  bool resume = true;  ///< reuse finished experiments found in <output>/.runs/
  RunInfo run_info;    ///< provenance for the summaries (resumed is set)

  /// InputError naming the option for a non-positive count or time, an unknown planner or
  /// objective.
  void validate() const;
};

/// What the benchmark did.
struct OmplBenchmarkSummary {
  int experiments = 0, resumed = 0, ran = 0, failed = 0;
};

/// Runs (or resumes) the benchmark and writes the output folder; progress lines go to `out`.
OmplBenchmarkSummary runOmplBenchmarkSuite(const OmplBenchmarkOptions& options, std::ostream& out);

}  // namespace terranav
