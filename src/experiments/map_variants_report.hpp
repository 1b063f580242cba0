#pragma once
// The report of `bench variants`: rates per family, method and reference, the runs' CSV and
// one figure per family.

#include <string>
#include <vector>

#include "table1_records.hpp"
#include "terranav/experiments/map_variants.hpp"
#include "terranav/navigation/scenario.hpp"

namespace terranav::variants {

/// One finished run with the family, method and reference it belongs to.
struct VariantRun {
  std::string family, method, reference;
  table1::TaskRecord record;
};

/// Writes variants.md, tasks.csv, <family>.png (the first variant of each family in `firsts`)
/// and README.md; returns the Markdown text.
std::string writeVariantsReport(const MapVariantsOptions& options,
                                const std::vector<VariantRun>& runs,
                                const std::vector<const Scenario*>& firsts, int resumed);

}  // namespace terranav::variants
