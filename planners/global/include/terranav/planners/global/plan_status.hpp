#pragma once
// Outcome of a global planning query. Expected outcomes are values, not exceptions.

namespace terranav {

/// What a planner returned.
enum class PlanStatus {
  kSolved,        ///< a path that reaches the goal
  kApproximate,   ///< a path that ends short of the goal (sampling planners)
  kTimeout,       ///< the time limit passed before any path was found
  kInvalidStart,  ///< the start pose is off the map or invalid
  kInvalidGoal,   ///< the goal pose is off the map or invalid
  kNoPath,        ///< the search proved that no path exists (or the planner gave up)
};

/// Lower-case name for messages and tables ("solved", "timeout", ...).
const char* toString(PlanStatus status);

/// True for kSolved.
inline bool isSolved(PlanStatus status) { return status == PlanStatus::kSolved; }

}  // namespace terranav
