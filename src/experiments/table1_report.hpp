#pragma once
// Table 1's output files from the finished tasks: table1.md, tasks.csv, config/*.yaml and one
// trajectory figure per map. Private to the layer.

#include <string>
#include <vector>

#include "table1_records.hpp"
#include "table1_spec.hpp"
#include "terranav/experiments/table1.hpp"

namespace terranav::table1 {

/// Everything the report reads: the run's maps, pairs, methods and finished records.
struct ReportInput {
  const Table1Options* options = nullptr;
  const std::vector<std::unique_ptr<MapContext>>* maps = nullptr;
  const std::vector<std::unique_ptr<PairContext>>* pairs = nullptr;
  const std::vector<std::string>* method_ids = nullptr;
  std::vector<const TaskRecord*> records;  ///< ordered by (map, method, task)
};

/// Writes tasks.csv, config/*.yaml, the PNGs (when enabled) and table1.md; returns the table.
std::string writeReport(const ReportInput& in, const RunInfo& info);

}  // namespace terranav::table1
