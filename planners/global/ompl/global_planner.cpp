#include "terranav/planners/global/global_planner.hpp"

#include <chrono>
#include <cmath>
#include <sstream>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "terranav/planners/global/ompl_adapter.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace terranav {
namespace {

// The valid heading closest to `preferred` among 32 evenly spaced ones (preferred first).
std::optional<double> validHeading(const TerrainPlanningContext& context, const Eigen::Vector2d& p,
                                   double preferred) {
  for (int k = 0; k <= 16; ++k)
    for (int sign : {1, -1}) {
      const double yaw = wrapAngle(preferred + sign * k * M_PI / 16);
      if (context.isValid({p.x(), p.y(), yaw})) return yaw;
      if (k == 0 || k == 16) break;
    }
  return std::nullopt;
}

// The pose to plan from or to: the requested one when its yaw was given (if valid), else the
// requested position at the valid heading closest to `heading`; nullopt when there is none.
std::optional<Pose2> usablePose(const TerrainPlanningContext& context, const Pose2& requested,
                                bool yaw_given, double heading) {
  if (yaw_given) return context.isValid(requested) ? std::optional<Pose2>(requested) : std::nullopt;
  const auto yaw = validHeading(context, requested.position(), heading);
  if (!yaw) return std::nullopt;
  Pose2 pose = requested;
  pose.yaw = *yaw;
  return pose;
}

// The outcome of an OMPL solve as a PlanStatus.
PlanStatus toPlanStatus(ob::PlannerStatus status) {
  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::EXACT_SOLUTION:
      return PlanStatus::kSolved;
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
      return PlanStatus::kApproximate;
    case ob::PlannerStatus::INVALID_START:
      return PlanStatus::kInvalidStart;
    case ob::PlannerStatus::INVALID_GOAL:
      return PlanStatus::kInvalidGoal;
    case ob::PlannerStatus::TIMEOUT:
      return PlanStatus::kTimeout;
    default:
      return PlanStatus::kNoPath;
  }
}

// The query from start to goal (reached within half a cell) under the objective.
ob::ProblemDefinitionPtr problemDefinition(const ob::SpaceInformationPtr& si,
                                           const TerrainPlanningContext& context,
                                           const Pose2& start_pose, const Pose2& goal_pose,
                                           ObjectiveKind objective) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  fromPose(start_pose, start.get());
  fromPose(goal_pose, goal.get());
  pdef->addStartState(start);
  auto goal_state = std::make_shared<ob::GoalState>(si);
  goal_state->setState(goal);
  goal_state->setThreshold(0.5 * context.map().resolution());
  pdef->setGoal(goal_state);
  pdef->setOptimizationObjective(makeObjective(si, context, objective));
  return pdef;
}

}  // namespace

void setOmplSeed(std::uint32_t seed) { ompl::RNG::setSeed(seed); }

PlanResult planPath(const TerrainPlanningContext& context, const PlanRequest& request) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  result.planner = request.planner;
  const ObjectiveKind objective = parseObjective(request.objective, "plan request");
  const Eigen::Vector2d d = request.goal.position() - request.start.position();
  const double heading = d.squaredNorm() > 0 ? std::atan2(d.y(), d.x()) : 0.0;

  auto si = makeSpaceInformation(context);
  ob::PlannerPtr planner = makePlanner(request.planner, si, context, objective);
  if (request.planner_params) applyPlannerParams(*planner, *request.planner_params);

  result.start = request.start;
  result.goal = request.goal;
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto start_pose = usablePose(context, request.start, request.start_yaw_given, heading);
  if (!start_pose) {
    result.status = PlanStatus::kInvalidStart;
    result.time_s = elapsed();
    return result;
  }
  result.start = *start_pose;
  const auto goal_pose = usablePose(context, request.goal, request.goal_yaw_given, heading);
  if (!goal_pose) {
    result.status = PlanStatus::kInvalidGoal;
    result.time_s = elapsed();
    return result;
  }
  result.goal = *goal_pose;

  auto pdef = problemDefinition(si, context, result.start, result.goal, objective);
  planner->setProblemDefinition(pdef);
  planner->setup();

  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(request.time_limit_s);
  if (request.should_stop)
    ptc = ob::plannerOrTerminationCondition(ptc,
                                            ob::PlannerTerminationCondition(request.should_stop));
  ob::PlannerStatus status = ob::PlannerStatus::ABORT;
  try {
    status = planner->solve(ptc);
  } catch (const ompl::Exception&) {
    // Some OMPL planners throw when their search fails; that outcome is "no path".
    status = ob::PlannerStatus::ABORT;
  }
  result.time_s = elapsed();
  result.status = toPlanStatus(status);
  if (result.status == PlanStatus::kApproximate && !request.accept_approximate)
    result.status = PlanStatus::kTimeout;
  if (result.status == PlanStatus::kSolved || result.status == PlanStatus::kApproximate) {
    const auto& path = static_cast<const og::PathGeometric&>(*pdef->getSolutionPath());
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      result.path.push_back(toPose(path.getState(i)));
    result.metrics = context.evaluate(result.path);
  }
  return result;
}

std::string summary(const PlanResult& r) {
  std::ostringstream out;
  out << "planner=" << r.planner << " status=" << toString(r.status);
  if (!r.path.empty())
    out << " length_m=" << r.metrics.length_m << " cost=" << r.metrics.cost
        << " min_clearance_m=" << r.metrics.min_clearance_m
        << " max_slope_rad=" << r.metrics.max_slope_rad
        << " valid=" << (r.metrics.valid ? "yes" : "no");
  out << " time_s=" << r.time_s;
  return out.str();
}

}  // namespace terranav
