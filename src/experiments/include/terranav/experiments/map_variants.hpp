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
#include <utility>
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

/// Fixed values of a generator's parameters, (name, value): e.g. {"width_m", 3.0} for ramps.
using MapGeneratorSettings = std::vector<std::pair<std::string, double>>;

/// The parameters of a family's generator, in draw order:
///  - cone: base_diameter_m, top_diameter_m, center_x_m, center_y_m, height_m;
///  - ramp: height_m, edge_x_m (where the upper surface starts), slope_rad, width_m, center_y_m;
///  - pits: pit1_x_m, pit2_x_m (their -x edges), length_m, depth_m (both pits).
/// Empty for an unknown family.
std::vector<std::string> mapGeneratorParameters(const std::string& family);

/// Throws InputError naming `source`, "set.<name>" and the value unless `name` is a parameter
/// of `family` and `value` lies within its limits.
void checkMapGeneratorSetting(const std::string& family, const std::string& name, double value,
                              const std::string& source);

/// The scenario YAML of variant `index` of `family` (cone, ramp or pits), drawn from `seed`.
/// `fixed` parameters replace their draws; every parameter is still drawn, so the others keep
/// the values they have without it (the same world but for the fixed ones). Throws InputError
/// naming `source` for an unknown parameter, a value out of its limits or an impossible world.
std::string mapVariantYaml(const std::string& family, int index, int tasks, std::uint64_t seed,
                           const MapGeneratorSettings& fixed = {},
                           const std::string& source = "map generator");

/// What the run did.
struct MapVariantsSummary {
  int runs = 0, computed = 0, resumed = 0;
  std::string markdown;
};

/// Generates the scenarios, runs (or resumes) every task and writes the report.
MapVariantsSummary runMapVariants(const MapVariantsOptions& options, std::ostream& progress);

}  // namespace terranav
