#pragma once
// One global planning query (`terranav plan`) with any registered planner, planned in a forked
// child so that a planner crashing inside OMPL ends with one error line; printed (status,
// length, cost, time, min clearance, max slope), written as CSV and rendered.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/planners/global/global_planner.hpp"

namespace terranav {

/// What to plan and where to write it.
struct PlanningRunOptions {
  std::string input;         ///< scenario or map file
  std::string authors_data;  ///< the authors' folder for "authors:" references
  std::string planner = "thetastar";
  bool line_given = false;  ///< start and goal below are used instead of a task
  Pose2 start, goal;
  bool start_yaw_given = false, goal_yaw_given = false;
  int task_id = -1;  ///< task to plan; used when line_given is false
  double time_limit_s = 1.0;
  std::string objective = "terrain";
  std::string params_file;  ///< {planner: {parameter: value}} YAML; empty = none
  std::string costs;        ///< controller preset (file or name) for the costs; empty = built-in
  std::string source_dir;   ///< repository root holding scenarios/controllers/
  std::string csv;          ///< path CSV; empty = none
  std::string png;          ///< figure; empty = none
  std::uint32_t seed = 1;
};

/// Plans `request` in a forked child. RunFailure when the child crashed or returned nothing; an
/// InputError in the child is rethrown as one here.
PlanResult planInChildProcess(const TerrainPlanningContext& context, const PlanRequest& request);

/// Runs the query and writes the requested files; the result line goes to `out`. An unusable
/// start or goal is an InputError naming the input and option.
void runPlanning(const PlanningRunOptions& options, std::ostream& out);

}  // namespace terranav
