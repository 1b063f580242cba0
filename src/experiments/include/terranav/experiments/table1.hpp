#pragma once
// The paper's Table 1 experiment (`terranav bench table1`): MPPI with each controller preset on
// the authors' three maps (100 tasks each, read from their folder) and on the procedural
// versions of those maps (scenarios/cone.yaml, ramp.yaml, pits.yaml), under the authors'
// protocol (path_follower.hpp). Tasks run in parallel, one controller per task, seeded per task
// (deriveSeed), so the trajectories do not depend on the thread count. Every finished task is
// kept in the result store <output>/.runs/ (result_store.hpp: job key <map>_<method>_<task>,
// fingerprint over the build, the map, task, scenario and preset files and the protocol), so an
// interrupted run resumes; the summary files
// (table1.md, tasks.csv, config/, one PNG per map) are rebuilt from all tasks at the end.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/run_info.hpp"
#include "terranav/navigation/path_follower.hpp"

namespace terranav {

/// What to run and where to write it.
struct Table1Options {
  std::string authors_data_dir;  ///< the authors' folder (data/, results/); empty = skip their maps
  std::string source_dir;        ///< repository root: scenarios/ and scenarios/controllers/
  std::string output_dir = "results/table1";
  std::vector<std::string> maps;     ///< map ids (table1MapIds()); empty = every available map
  std::vector<std::string> methods;  ///< method ids (table1MethodIds()); empty = all
  int tasks = 0;                     ///< first N tasks of each map; 0 = all
  int threads = 0;                   ///< worker threads; 0 = hardware concurrency
  std::uint64_t seed = 1;
  bool resume = true;   ///< reuse finished tasks found in <output>/.runs/
  bool figures = true;  ///< write one PNG per map
  FollowOptions follow;
  PlantKind plant = PlantKind::kKinematic;  ///< the Bullet plant keys its jobs <...>_bullet
  /// Kinematic plant: replay each success's executed trajectory on the Bullet robot
  /// (checkTrajectory, at the trajectory's own speeds) and report it physically safe or not
  /// (jobs keyed <...>_replay).
  bool replay_bullet = false;
  /// "line": the authors' straight line to the goal; "global": a Theta* path on the map with the
  /// method's terrain costs, followed by its part ahead (jobs keyed <...>_global).
  std::string reference = "line";
  RunInfo run_info;  ///< command, revision, machine for the table's header (resumed is set)

  void validate() const;
};

/// What the run did.
struct Table1Summary {
  int runs = 0;      ///< tasks in the table
  int computed = 0;  ///< tasks simulated by this call
  int resumed = 0;   ///< tasks read back from an earlier call
  std::string table_path;
  std::string markdown;  ///< the table text written to table_path
};

/// Map ids: authors_1, authors_2, authors_3, cone, ramp, pits.
std::vector<std::string> table1MapIds();
/// Method ids: SR and ST (the authors' presets, unchanged), SR+ and ST+ (tuned presets).
std::vector<std::string> table1MethodIds();

/// Runs (or resumes) the experiment and writes the results; progress lines go to `progress`.
/// Throws InputError for unknown ids, missing files or an unusable output folder.
Table1Summary runTable1(const Table1Options& options, std::ostream& progress);

/// One of the authors' per-task results files (results/map_M_{sr,trav}_result_task_K.txt).
struct AuthorsTaskResult {
  bool reached = false;
  int steps = 0;               ///< poses in the file (one per control step)
  double path_length_m = 0.0;  ///< along the recorded poses
  double control_time_s = 0.0;
};

/// Reads one of the authors' results files; throws InputError naming the file and line.
AuthorsTaskResult readAuthorsTaskResult(const std::string& path);

}  // namespace terranav
