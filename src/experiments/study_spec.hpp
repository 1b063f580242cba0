#pragma once
// A study file (studies/*.yaml, format in studies/README.md) and its expansion into trials:
// scenarios x their tasks x seeds x methods x factor levels (a grid) x sampled draws, in that
// nesting order. A trial's id hashes what it is (scenario, task, seed, method, levels), so it
// stays the same when other scenarios, methods or levels are added. Private to the layer.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "terranav/navigation/scenario.hpp"

namespace terranav::study {

/// A key = value setting of a trial: a factor level, a sampled draw or a method's `set:`.
using Setting = std::pair<std::string, std::string>;

/// Where scenarios come from: one file, or `variants` generated maps of a Table 1 family.
struct ScenarioSource {
  std::string file;    ///< a scenario file (relative: to the source folder)
  std::string family;  ///< cone, ramp or pits for generated maps
  int variants = 0;
  int tasks = 20;  ///< tasks per generated map
  std::uint64_t seed = 1;
  /// Generator parameters fixed for every map of the source (`set:`), as (name, value).
  std::vector<std::pair<std::string, double>> set;
};

/// A method: a controller preset (name under scenarios/controllers or a file) and the preset
/// keys it changes.
struct Method {
  std::string name, preset;
  std::vector<Setting> set;
};

/// A factor of the grid and its levels (as text).
struct Factor {
  std::string key;
  std::vector<std::string> levels;
};

/// Seeded random or Latin-hypercube draws of numeric preset keys.
struct Sampling {
  std::string method;  ///< random | latin_hypercube
  int count = 0;
  std::uint64_t seed = 1;
  std::vector<std::pair<std::string, std::pair<double, double>>> ranges;
};

/// A parsed study file.
struct Spec {
  std::string file, name, description;
  std::string text_hash;  ///< content hash of the file
  std::vector<std::uint64_t> seeds;
  int tasks = 0;  ///< first N tasks of each scenario; 0 = all
  std::vector<ScenarioSource> scenarios;
  std::vector<Method> methods;
  std::vector<Factor> factors;
  /// `world.<parameter>` factors: each level generates the maps of every generated source whose
  /// family has that parameter (mapGeneratorParameters), the other draws kept.
  std::vector<Factor> world_factors;
  Sampling sampling;  ///< count 0: none
  bool record_trajectories = false;
};

/// Reads and checks a study file; InputError names the file, key and value.
Spec loadSpec(const std::string& file);

/// Trial-level keys besides preset keys (mppi.*, costs.*, terrain.*, robot_overrides.*).
bool isProtocolKey(const std::string& key);
/// The prefix of a generator parameter's key: `world.<name>` selects the map, not the preset.
inline const std::string kWorldPrefix = "world.";
bool isWorldKey(const std::string& key);
/// `<name>` of `world.<name>`.
std::string worldParameter(const std::string& key);
/// A key a trial sets in its controller preset (mppi.*, costs.*, terrain.*, robot_overrides.*):
/// not a protocol key, not a world parameter, not the draw index "sample".
bool isPresetKey(const std::string& key);

/// A loaded scenario of the study and the group its results are reported under.
struct StudyScenario {
  std::string label;   ///< unique in the study
  std::string family;  ///< generated: the family; a file: its scenario name
  Scenario scenario;
  std::string content_hash;  ///< map cells, tasks and robot: what a trial's result depends on
  /// A generated map's fixed parameters ("world.<name>", value): its trials' first levels.
  std::vector<Setting> levels;
};

/// One trial.
struct Trial {
  std::size_t index = 0;
  std::string id;  ///< 16 hex digits
  int scenario = 0, method = 0;
  int task = 0;  ///< task id
  std::size_t task_index = 0;
  std::uint64_t seed = 0;
  /// The scenario's world levels, grid factors in spec order, then the draw (with "sample").
  std::vector<Setting> levels;
  /// The setting of `key` (method `set:` first is not included), or `fallback`.
  std::string level(const std::string& key, const std::string& fallback) const;
};

/// Loads (or generates into `generated_dir`) every scenario of the spec.
std::vector<StudyScenario> loadScenarios(const Spec& spec, const std::string& source_dir,
                                         const std::string& authors_data_dir,
                                         const std::string& generated_dir);

/// Every trial in the deterministic order; indices 0..n-1.
std::vector<Trial> expandTrials(const Spec& spec, const std::vector<StudyScenario>& scenarios);

/// The grid levels and draws of the spec as lists of settings, in trial order.
std::vector<std::vector<Setting>> levelCombinations(const Spec& spec);

}  // namespace terranav::study
