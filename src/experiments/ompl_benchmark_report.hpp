#pragma once
// The OMPL benchmark's output files from its rows: runs.tsv lines, per-map summaries and cost
// charts, the first-path figures and benchmark.db. Private to the layer.

#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "terranav/experiments/ompl_benchmark.hpp"
#include "terranav/navigation/scenario.hpp"
#include "terranav/planners/global/ompl/benchmark_runner.hpp"

namespace terranav::ompl_bench {

/// A scenario loaded for the benchmark, with its planning context and chosen queries.
struct BenchMap {
  std::string name;
  std::string file;
  Scenario scenario;
  std::unique_ptr<TerrainPlanningContext> ctx;
  std::vector<NavTask> queries;
};

/// One row of runs.tsv (no newline).
std::string tsvLine(const BenchmarkRun& r);
/// One row of tsvLine's format; nullopt unless it has its 13 readable fields.
std::optional<BenchmarkRun> parseTsv(const std::string& line);
/// Rows of tsvLine's format, one a line; nullopt when a line is malformed.
std::optional<std::vector<BenchmarkRun>> parseRows(const std::string& text);

/// <output>/paths/<map>_q<query>_<planner>.csv, a planner's first path on a query.
std::string pathCsvFile(const OmplBenchmarkOptions& o, const std::string& map_name, int query,
                        const std::string& planner);

/// Writes paths_<map>.png, runs.tsv, summary_<map>.md and costs_<map>.png.
void writeReport(const OmplBenchmarkOptions& o, const std::vector<std::unique_ptr<BenchMap>>& maps,
                 const std::vector<BenchmarkRun>& rows, std::ostream& out);

/// Loads the logs into <output>/benchmark.db with ompl_benchmark_statistics when installed.
void writeStatisticsDb(const OmplBenchmarkOptions& o, const std::vector<std::string>& logs,
                       std::ostream& out);

}  // namespace terranav::ompl_bench
