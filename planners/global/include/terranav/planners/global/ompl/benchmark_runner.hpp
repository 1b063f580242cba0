#pragma once
// One OMPL benchmark experiment (ompl::tools::Benchmark): one query on one map with a list of
// planners, every solved path re-checked and its cost recomputed by the context's shared
// evaluator, those figures added to OMPL's log as extra run properties. No OMPL type appears
// here, so the experiments layer drives it without OMPL headers.

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/planners/global/terrain_planning.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {

/// One run's metrics (a row of the benchmark's runs.tsv).
struct BenchmarkRun {
  std::string map, planner;
  int query = 0, run = 0;
  bool solved = false, valid = false;
  double time_s = 0, first_time_s = 0, length_m = 0, cost = 0, clearance_m = 0, slope_rad = 0;
  bool crashed = false;  ///< the planner killed its experiment's process (no metrics)
};

/// What one experiment runs.
struct BenchmarkRequest {
  std::string name;      ///< the experiment's (and OMPL log's) name
  std::string map_name;  ///< recorded as the experiment parameter "map"
  int query = 0;         ///< index of the query on its map
  NavTask task;          ///< start and goal
  std::vector<std::string> planners;
  int runs = 1;
  double time_limit_s = 1.0;
  std::string objective = "terrain";
  /// Called before each run with the planner's name and its run index (progress markers,
  /// fault injection).
  std::function<void(const std::string& planner, int run)> before_run;
};

/// What one experiment produced.
struct BenchmarkOutcome {
  std::string log_text;               ///< OMPL's .log format (benchmarkLogText)
  std::vector<BenchmarkRun> runs;     ///< in the order they ran
  std::map<std::string, Path> first;  ///< each planner's path of run 0, when it solved
};

/// Runs the experiment in this process; a planner that crashes takes the process with it.
BenchmarkOutcome runOmplBenchmark(const TerrainPlanningContext& context,
                                  const BenchmarkRequest& request);

}  // namespace terranav
