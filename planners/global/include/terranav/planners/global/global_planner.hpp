#pragma once
// One entry point for a global planning query with any registered planner (grid or OMPL):
// PlanRequest in, PlanResult out. The start and goal are checked with the validity predicate
// first (invalid start / goal are statuses, never exceptions); the returned path is re-checked
// and its cost recomputed by the context's shared evaluator.

#include <cstdint>
#include <functional>
#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/planners/global/plan_status.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

class ConfigNode;

/// A global planning query.
struct PlanRequest {
  std::string planner = "thetastar";  ///< a name from plannerNames()
  Pose2 start;
  Pose2 goal;
  bool start_yaw_given = false;  ///< else the valid heading closest to the goal direction
  bool goal_yaw_given = false;   ///< else the valid heading closest to the arrival direction
  double time_limit_s = 1.0;
  std::string objective = "terrain";           ///< terrain | length
  bool accept_approximate = false;             ///< else an approximate path is reported as kTimeout
  const ConfigNode* planner_params = nullptr;  ///< optional {param: value} for the planner
  /// Optional extra stop condition (polled with the time limit), e.g. an iteration budget.
  std::function<bool()> should_stop;
};

/// Outcome of a query.
struct PlanResult {
  std::string planner;
  PlanStatus status = PlanStatus::kNoPath;
  Path path;
  PathMetrics metrics;  ///< from TerrainPlanningContext::evaluate (empty path: defaults)
  double time_s = 0.0;  ///< wall time of setup and solve
  Pose2 start, goal;    ///< the poses planned between (yaw chosen when not given)
};

/// Plans one query. Throws InputError only for a bad request (unknown planner, objective or
/// parameter); every planning outcome is a status.
PlanResult planPath(const TerrainPlanningContext& context, const PlanRequest& request);

/// Sets OMPL's global seed. OMPL accepts it once per process, before any planner or sampler
/// exists; call it at program start.
void setOmplSeed(std::uint32_t seed);

/// "status=solved length=... cost=... time=... min_clearance=... max_slope=..." on one line.
std::string summary(const PlanResult& result);

}  // namespace terranav
