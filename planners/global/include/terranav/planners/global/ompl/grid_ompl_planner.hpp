#pragma once
// The grid planners (A*, Theta*, Lazy Theta*) as an ompl::base::Planner, so they run inside
// ompl::tools::Benchmark and appear in its logs like any other planner.

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/planners/global/grid/grid_planner.hpp"

namespace terranav {

/// Grid A*, Theta* or Lazy Theta* as an OMPL planner over a copy of a cost grid (the context's
/// searchGrid, or the same mask at uniform cost for the length objective); the termination
/// condition is polled during the search. Needs a GoalState.
class GridOmplPlanner : public ompl::base::Planner {
 public:
  /// A planner named after the algorithm over its own copy of `grid`.
  GridOmplPlanner(const ompl::base::SpaceInformationPtr& si, CostGrid grid,
                  GridAlgorithm algorithm);
  /// One grid query from the first start to the goal state.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

 private:
  CostGrid grid_;
  GridPlanner planner_;
  GridAlgorithm algorithm_;
};

}  // namespace terranav
