#include "terranav/planners/global/ompl_adapter.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sst/SST.h>

#include <ompl/config.h>
#include <ompl/util/Console.h>

#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace terranav {
namespace {

Eigen::Vector2d planar(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY()};
}

// The grid's cost per metre in the state's cell; +inf off the grid.
double costPerMetreAt(const CostGrid& grid, const ob::State* s) {
  const auto cell = grid.geometry.cellAt(planar(s));
  return cell ? grid.cost_per_m(cell->ix, cell->iy) : std::numeric_limits<double>::infinity();
}

// c_min * planar distance from the state to the goal state: admissible for both objectives.
ob::Cost planarCostToGo(const ob::State* state, const ob::Goal* goal, double c_min) {
  const auto* gs = dynamic_cast<const ob::GoalState*>(goal);
  if (!gs) return ob::Cost(0.0);
  return ob::Cost(c_min * (planar(state) - planar(gs->getState())).norm());
}

}  // namespace

Pose2 toPose(const ob::State* state) {
  const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

void fromPose(const Pose2& pose, ob::State* state) {
  auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  se2->setXY(pose.x, pose.y);
  // OMPL's SO2 accepts [-pi, pi): map wrapAngle's +pi to -pi.
  const double yaw = wrapAngle(pose.yaw);
  se2->setYaw(yaw >= M_PI ? yaw - 2.0 * M_PI : yaw);
}

TerrainValidityChecker::TerrainValidityChecker(const ob::SpaceInformationPtr& si,
                                               const TerrainPlanningContext& context)
    : ob::StateValidityChecker(si), context_(context) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool TerrainValidityChecker::isValid(const ob::State* state) const {
  return context_.validity().isValid(toPose(state));
}

double TerrainValidityChecker::clearance(const ob::State* state) const {
  return context_.validity().clearance(planar(state));
}

TerrainMotionValidator::TerrainMotionValidator(const ob::SpaceInformationPtr& si,
                                               const TerrainPlanningContext& context)
    : ob::MotionValidator(si), context_(context), step_m_(0.5 * context.map().resolution()) {}

bool TerrainMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2) const {
  std::pair<ob::State*, double> unused{nullptr, 0.0};
  return checkMotion(s1, s2, unused);
}

bool TerrainMotionValidator::checkMotion(const ob::State* s1, const ob::State* s2,
                                         std::pair<ob::State*, double>& last_valid) const {
  const Eigen::Vector2d a = planar(s1), b = planar(s2);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m_)));
  bool ok = traceSegment(context_.evalGrid(), a, b).free && context_.validity().isValid(toPose(s2));
  ob::State* tmp = si_->allocState();
  int last_ok = ok ? n : 0;
  // Heading-dependent checks (tip-over, chassis) at interpolated poses, half a cell apart.
  for (int k = 1; k < n; ++k) {
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / n, tmp);
    if (!context_.validity().isValid(toPose(tmp))) {
      ok = false;
      last_ok = k - 1;
      break;
    }
  }
  if (!ok) {
    if (!traceSegment(context_.evalGrid(), a, b).free) {
      // Walk back to the last sample whose prefix traces free.
      while (last_ok > 0) {
        si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(last_ok) / n, tmp);
        if (traceSegment(context_.evalGrid(), a, planar(tmp)).free) break;
        --last_ok;
      }
    }
    last_valid.second = static_cast<double>(last_ok) / n;
    if (last_valid.first)
      si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    ++invalid_;
  } else {
    ++valid_;
  }
  si_->freeState(tmp);
  return ok;
}

TerrainCostObjective::TerrainCostObjective(const ob::SpaceInformationPtr& si,
                                           const TerrainPlanningContext& context)
    : ob::OptimizationObjective(si), context_(context) {
  description_ = "terrain cost";
  const CostGrid& grid = context.evalGrid();
  c_max_ = grid.c_min;
  for (Eigen::Index i = 0; i < grid.cost_per_m.size(); ++i)
    if (std::isfinite(grid.cost_per_m.data()[i]))
      c_max_ = std::max(c_max_, static_cast<double>(grid.cost_per_m.data()[i]));
  const double c_min = context.evalGrid().c_min;
  setCostToGoHeuristic(
      [c_min](const ob::State* s, const ob::Goal* g) { return planarCostToGo(s, g, c_min); });
}

ob::Cost TerrainCostObjective::stateCost(const ob::State* s) const {
  return ob::Cost(costPerMetreAt(context_.evalGrid(), s));
}

ob::Cost TerrainCostObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  const Eigen::Vector2d a = planar(s1), b = planar(s2);
  const SegmentTrace t = traceSegment(context_.evalGrid(), a, b);
  // Validity is the motion validator's job: a blocked segment gets a finite upper estimate
  // (lazy planners such as LazyPRM* weigh edges before checking them).
  if (!t.free) return ob::Cost(c_max_ * (a - b).norm());
  // Never below the heuristic, and exactly the heuristic where the terrain costs c_min per
  // metre: AIT* asserts that its forward search never improves an expanded vertex, which a
  // rounding difference between two equal-cost edges was enough to break.
  const double bound = context_.evalGrid().c_min * (a - b).norm();
  return ob::Cost(t.cost <= bound * (1.0 + 1e-9) ? bound : t.cost);
}

ob::Cost TerrainCostObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost(context_.evalGrid().c_min * (planar(s1) - planar(s2)).norm());
}

ob::InformedSamplerPtr TerrainCostObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& problem, unsigned int max_calls) const {
  if (context_.evalGrid().c_min >= 1.0)
    return std::make_shared<ob::PathLengthDirectInfSampler>(problem, max_calls);
  return ob::OptimizationObjective::allocInformedStateSampler(problem, max_calls);
}

PlanarLengthObjective::PlanarLengthObjective(const ob::SpaceInformationPtr& si)
    : ob::PathLengthOptimizationObjective(si) {
  description_ = "planar path length";
  setCostToGoHeuristic(
      [](const ob::State* s, const ob::Goal* g) { return planarCostToGo(s, g, 1.0); });
}

ob::Cost PlanarLengthObjective::motionCost(const ob::State* s1, const ob::State* s2) const {
  return ob::Cost((planar(s1) - planar(s2)).norm());
}

ob::Cost PlanarLengthObjective::motionCostHeuristic(const ob::State* s1,
                                                    const ob::State* s2) const {
  return motionCost(s1, s2);
}

ObjectiveKind parseObjective(const std::string& text, const std::string& source) {
  if (text == "terrain") return ObjectiveKind::kTerrain;
  if (text == "length") return ObjectiveKind::kLength;
  throwInputError(source, "objective", "expected terrain or length", text);
}

const char* toString(ObjectiveKind kind) {
  return kind == ObjectiveKind::kTerrain ? "terrain" : "length";
}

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
  const GridPlanResult r =
      planner_.plan(algorithm_, planar(start), planar(goal->getState()), [&] { return ptc(); });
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

ob::SpaceInformationPtr makeSpaceInformation(const TerrainPlanningContext& context) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  const GridGeometry& g = context.map().geometry();
  ob::RealVectorBounds bounds(2);
  const Eigen::Vector2d hi = g.maxCorner() - Eigen::Vector2d::Constant(1e-6 * g.resolution);
  bounds.setLow(0, g.origin.x());
  bounds.setLow(1, g.origin.y());
  bounds.setHigh(0, hi.x());
  bounds.setHigh(1, hi.y());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<TerrainValidityChecker>(si, context));
  si->setMotionValidator(std::make_shared<TerrainMotionValidator>(si, context));
  // Half a cell as a fraction of the space's extent (used by planners that interpolate).
  si->setStateValidityCheckingResolution(0.5 * g.resolution / space->getMaximumExtent());
  si->setup();
  return si;
}

ob::OptimizationObjectivePtr makeObjective(const ob::SpaceInformationPtr& si,
                                           const TerrainPlanningContext& context,
                                           ObjectiveKind kind) {
  if (kind == ObjectiveKind::kLength) return std::make_shared<PlanarLengthObjective>(si);
  return std::make_shared<TerrainCostObjective>(si, context);
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names = {
      "astar",    "thetastar", "lazythetastar", "rrtconnect", "rrtstar",     "informedrrtstar",
      "bitstar",  "abitstar",  "aitstar",       "prmstar",    "lazyprmstar", "fmtstar",
      "bfmtstar", "lbtrrt",    "trrt",          "sst"};
  return names;
}

bool isGridPlanner(const std::string& name) {
  return name == "astar" || name == "thetastar" || name == "lazythetastar";
}

namespace {

// The per-metre terrain cost of the state's cell as a mechanical-work objective: motions cost
// only their rise in terrain cost (plus OMPL's tiny length weight).
class TerrainWorkObjective : public ob::MechanicalWorkOptimizationObjective {
 public:
  TerrainWorkObjective(const ob::SpaceInformationPtr& si, const CostGrid& grid)
      : ob::MechanicalWorkOptimizationObjective(si), grid_(grid) {}
  ob::Cost stateCost(const ob::State* s) const override {
    return ob::Cost(costPerMetreAt(grid_, s));
  }

 private:
  const CostGrid& grid_;
};

// OMPL's T-RRT runs its transition test on the objective's motion cost and cools after every
// accepted motion by exp(cost / (0.1 * state-cost range)): it expects a cost *rise* (mechanical
// work, zero on level ground), as in the T-RRT paper. Given the terrain path integral (at least
// the motion's length), it cooled until it rejected nearly every extension on the authors' map
// 2. This T-RRT keeps the problem's objective for everything else but tests transitions on the
// rise of the terrain cost per metre.
class TerrainTrrt : public og::TRRT {
 public:
  TerrainTrrt(const ob::SpaceInformationPtr& si, const CostGrid& grid)
      : og::TRRT(si), grid_(grid) {}
  void setup() override {
    og::TRRT::setup();
    opt_ = std::make_shared<TerrainWorkObjective>(si_, grid_);
    bestCost_ = worstCost_ = opt_->identityCost();
  }

 private:
  const CostGrid& grid_;
};

ob::PlannerPtr makeUnnamedPlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                                  const TerrainPlanningContext& context, ObjectiveKind objective) {
  if (isGridPlanner(name)) {
    CostGrid grid = context.searchGrid();
    if (objective == ObjectiveKind::kLength) grid = uniformCostGrid(grid.geometry, grid.free);
    const GridAlgorithm a = name == "astar"       ? GridAlgorithm::kAStar
                            : name == "thetastar" ? GridAlgorithm::kThetaStar
                                                  : GridAlgorithm::kLazyThetaStar;
    return std::make_shared<GridOmplPlanner>(si, std::move(grid), a);
  }
  if (name == "rrtconnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "rrtstar") return std::make_shared<og::RRTstar>(si);
  if (name == "informedrrtstar") return std::make_shared<og::InformedRRTstar>(si);
  // OMPL 1.5 names its default (k-nearest) BIT* "kBITstar".
  if (name == "bitstar") return std::make_shared<og::BITstar>(si, "kBITstar");  // renamed below
  if (name == "abitstar") return std::make_shared<og::ABITstar>(si);
  if (name == "aitstar") return std::make_shared<og::AITstar>(si);
  if (name == "prmstar") return std::make_shared<og::PRMstar>(si);
  if (name == "lazyprmstar") return std::make_shared<og::LazyPRMstar>(si);
  if (name == "fmtstar") return std::make_shared<og::FMT>(si);
  if (name == "bfmtstar") return std::make_shared<og::BFMT>(si);
  if (name == "lbtrrt") return std::make_shared<og::LBTRRT>(si);
  if (name == "trrt") {
    if (objective == ObjectiveKind::kTerrain)
      return std::make_shared<TerrainTrrt>(si, context.evalGrid());
    return std::make_shared<og::TRRT>(si);
  }
  if (name == "sst") {
    // OMPL's defaults (0.2 / 0.1) are sized for unit spaces; scale them to the map's cells so
    // witnesses near the goal survive pruning.
    auto sst = std::make_shared<og::SST>(si);
    const double res = context.map().resolution();
    sst->setSelectionRadius(4.0 * res);
    sst->setPruningRadius(1.0 * res);
    return sst;
  }
  throwInputError("planner registry", "planner",
                  "unknown planner; valid: " + io::joined(plannerNames()), name);
}

}  // namespace

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           const TerrainPlanningContext& context, ObjectiveKind objective) {
  // Registry names everywhere (logs, tables), not OMPL's class names.
  ob::PlannerPtr planner = makeUnnamedPlanner(name, si, context, objective);
  planner->setName(name);
  return planner;
}

void applyPlannerParams(ob::Planner& planner, const ConfigNode& params) {
  if (!params.isMap()) params.fail("expected a mapping of planner parameters");
  std::vector<std::string> valid;
  planner.params().getParamNames(valid);
  const std::string valid_text = valid.empty() ? "(none)" : io::joined(valid);
  // OMPL reports a rejected value on its console as well; the InputError below says it once.
  struct QuietOmpl {
    ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    QuietOmpl() { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); }
    ~QuietOmpl() { ompl::msg::setLogLevel(level); }
  } quiet;
  for (const auto& kv : params.yaml()) {
    const std::string key = kv.first.as<std::string>();
    TERRANAV_REQUIRE(planner.params().hasParam(key), params.source(), params.keyPath(key),
                     "unknown parameter of " + planner.getName() + "; valid: " + valid_text, key);
    const std::string value = params.child(key).as<std::string>();
    bool accepted = false;
    try {
      accepted = planner.params().setParam(key, value);
    } catch (const std::exception&) {
      accepted = false;  // OMPL 1.5 throws when a real-valued parameter does not parse
    }
    TERRANAV_REQUIRE(accepted, params.source(), params.keyPath(key),
                     "value rejected by " + planner.getName(), value);
  }
}

std::string benchmarkLogText(const ompl::tools::Benchmark& benchmark) {
  std::ostringstream log;
  benchmark.saveResultsToStream(log);
  const std::string text = log.str();
  const std::string version = "OMPL version " + std::to_string(OMPL_MAJOR_VERSION) + "." +
                              std::to_string(OMPL_MINOR_VERSION) + "." +
                              std::to_string(OMPL_PATCH_VERSION);
  return version + text.substr(std::min(text.find('\n'), text.size()));
}

}  // namespace terranav
