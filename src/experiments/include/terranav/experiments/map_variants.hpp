#pragma once
// Randomised variants of the paper's three Table 1 maps (`terranav bench variants`): a seeded
// generator writes scenario files of each family with random sizes and positions (a cone off
// centre, a ramp of random width, slope and height that is not lined up with the starts, two
// pits of random length, depth and place) and their own task sets, then MPPI runs every task
// with the tuned presets under the authors' straight-line reference and with a Theta* global
// path, and the success and safe-success rates per family come with 95 % Wilson intervals.
//
// Writes <output>/scenarios/<family>_<k>.yaml (the generated worlds, loadable by every
// command), <output>/variants.md (rates and lengths per family, method and reference),
// <output>/tasks.csv (one row per run), <output>/<family>.png (the first variant with both
// references' trajectories) and README.md. Finished runs are kept in <output>/.runs/.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What to generate and run.
struct MapVariantsOptions {
  std::string source_dir;  ///< repository root: scenarios/robots and scenarios/controllers
  std::string output_dir = "results/variants";
  std::vector<std::string> families;  ///< cone, ramp, pits; empty = all
  int variants = 5;                   ///< maps per family
  int tasks = 20;                     ///< tasks per map
  std::vector<std::string> methods;   ///< Table 1 method ids (SR, ST, SR+, ST+); empty = SR+, ST+
  std::uint64_t seed = 1;
  int threads = 0;  ///< 0 = hardware concurrency
  bool resume = true;
  RunInfo run_info;

  void validate() const;
};

/// The scenario YAML of variant `index` of `family` (cone, ramp or pits), drawn from `seed`.
std::string mapVariantYaml(const std::string& family, int index, int tasks, std::uint64_t seed);

/// What the run did.
struct MapVariantsSummary {
  int runs = 0, computed = 0, resumed = 0;
  std::string markdown;
};

/// Generates the scenarios, runs (or resumes) every task and writes the report.
MapVariantsSummary runMapVariants(const MapVariantsOptions& options, std::ostream& progress);

}  // namespace terranav
