#pragma once
// Scenario files (scenarios/*.yaml): a terrain (seeded primitives or a map file), tasks (explicit
// start/goal poses, the authors' task file, or a seeded generator), and robot and controller
// parameter sets by name; the robot preset is loaded with the scenario (RobotParams). Parsing
// is strict: an unknown key is an error listing the valid keys.
// The file format, every primitive and every task source are described in scenarios/README.md.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "terranav/robot/robot_params.hpp"
#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/map_io.hpp"
#include "terranav/terrain/terrain_builder.hpp"

namespace terranav {

/// Where relative data references in a scenario are resolved.
struct ScenarioContext {
  /// Folder of the authors' published experiments (holds data/ and results/); empty = unset.
  std::string authors_data_dir;
};

/// A loaded scenario: the terrain, its tasks, and named parameter presets.
struct Scenario {
  std::string name;
  std::string source_file;
  std::string description;
  ElevationMap map;
  /// Static boxes for the walls of `box` and `plateau` primitives (rigid-body simulation).
  std::vector<SolidBox> solids;
  std::vector<NavTask> tasks;
  std::string robot_name;  ///< robot preset name (empty = the built-in default robot)
  RobotParams robot;       ///< the robot, read from robot_file (defaults when there is none)
  std::string controller;  ///< controller preset name (empty = default)
  std::uint64_t seed = 0;
  /// Waypoints when the tasks come from a `route:` (task i goes from route[i] to route[i + 1]);
  /// empty otherwise.
  Path route;
  /// Resolved preset files (<scenario folder>/robots/<robot>.yaml, .../controllers/...); empty
  /// when the name is empty or the scenario wraps a bare map file.
  std::string robot_file;
  std::string controller_file;  ///< see robot_file
};

/// Default authors-data folder: $TERRANAV_AUTHORS_DATA if set and non-empty, else
/// ../shared/reference/authors-experiments relative to the working directory when it exists,
/// else "".
std::string defaultAuthorsDataDir();

/// Loads and builds a scenario file. Throws InputError naming file, key and value.
Scenario loadScenario(const std::string& path, const ScenarioContext& context);

/// Loads a scenario (.yaml) or a bare map file (.xml/.asc/.png) as a scenario without tasks.
Scenario loadMapOrScenario(const std::string& path, const ScenarioContext& context);

/// Resolves a data reference from a scenario: "authors:<rest>" against context.authors_data_dir,
/// a relative path against base_dir, an absolute path as is. Throws InputError naming source and
/// key when the authors folder is unset or the file does not exist.
std::string resolveScenarioPath(const std::string& reference, const std::string& base_dir,
                                const ScenarioContext& context, const std::string& source,
                                const std::string& key);

}  // namespace terranav
