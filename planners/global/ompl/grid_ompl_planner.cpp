#include "terranav/planners/global/ompl/grid_ompl_planner.hpp"

#include <cmath>

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>

#include "terranav/planners/global/ompl/state_space.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace terranav {

GridOmplPlanner::GridOmplPlanner(const ob::SpaceInformationPtr& si, CostGrid grid,
                                 GridAlgorithm algorithm)
    : ob::Planner(si, toString(algorithm)),
      grid_(std::move(grid)),
      planner_(grid_),
      algorithm_(algorithm) {
  specs_.recognizedGoal = ob::GOAL_STATE;
  specs_.provingSolutionNonExistence = true;
  specs_.approximateSolutions = false;
}

ob::PlannerStatus GridOmplPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  const ob::State* start = pis_.nextStart();
  if (!start) return ob::PlannerStatus::INVALID_START;
  const auto* goal = dynamic_cast<const ob::GoalState*>(pdef_->getGoal().get());
  if (!goal) return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  const GridPlanResult r = planner_.plan(algorithm_, planarPosition(start),
                                         planarPosition(goal->getState()), [&] { return ptc(); });
  switch (r.status) {
    case PlanStatus::kInvalidStart:
      return ob::PlannerStatus::INVALID_START;
    case PlanStatus::kInvalidGoal:
      return ob::PlannerStatus::INVALID_GOAL;
    case PlanStatus::kTimeout:
      return ob::PlannerStatus::TIMEOUT;
    case PlanStatus::kNoPath:
      return ob::PlannerStatus::ABORT;
    default:
      break;
  }
  auto path = std::make_shared<og::PathGeometric>(si_);
  path->append(start);
  ob::State* tmp = si_->allocState();
  for (size_t i = 1; i + 1 < r.points.size(); ++i) {
    const Eigen::Vector2d d = r.points[i + 1] - r.points[i];
    fromPose({r.points[i].x(), r.points[i].y(), std::atan2(d.y(), d.x())}, tmp);
    path->append(tmp);
  }
  si_->freeState(tmp);
  path->append(goal->getState());
  pdef_->addSolutionPath(path, false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace terranav
