#include "terranav/planners/global/ompl/objectives.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>

#include "terranav/core/error.hpp"
#include "terranav/planners/global/ompl/state_space.hpp"

namespace ob = ompl::base;

namespace terranav {
namespace {

// The grid's cost per metre in the state's cell; +inf off the grid.
double costPerMetreAt(const CostGrid& grid, const ob::State* s) {
  const auto cell = grid.geometry.cellAt(planarPosition(s));
  return cell ? grid.cost_per_m(cell->ix, cell->iy) : std::numeric_limits<double>::infinity();
}

// c_min * planar distance from the state to the goal state: admissible for both objectives.
ob::Cost planarCostToGo(const ob::State* state, const ob::Goal* goal, double c_min) {
  const auto* gs = dynamic_cast<const ob::GoalState*>(goal);
  if (!gs) return ob::Cost(0.0);
  return ob::Cost(c_min * (planarPosition(state) - planarPosition(gs->getState())).norm());
}

}  // namespace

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
  const Eigen::Vector2d a = planarPosition(s1), b = planarPosition(s2);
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
  return ob::Cost(context_.evalGrid().c_min * (planarPosition(s1) - planarPosition(s2)).norm());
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
  return ob::Cost((planarPosition(s1) - planarPosition(s2)).norm());
}

ob::Cost PlanarLengthObjective::motionCostHeuristic(const ob::State* s1,
                                                    const ob::State* s2) const {
  return motionCost(s1, s2);
}

TerrainWorkObjective::TerrainWorkObjective(const ob::SpaceInformationPtr& si, const CostGrid& grid)
    : ob::MechanicalWorkOptimizationObjective(si), grid_(grid) {}

ob::Cost TerrainWorkObjective::stateCost(const ob::State* s) const {
  return ob::Cost(costPerMetreAt(grid_, s));
}

ObjectiveKind parseObjective(const std::string& text, const std::string& source) {
  if (text == "terrain") return ObjectiveKind::kTerrain;
  if (text == "length") return ObjectiveKind::kLength;
  throwInputError(source, "objective", "expected terrain or length", text);
}

const char* toString(ObjectiveKind kind) {
  return kind == ObjectiveKind::kTerrain ? "terrain" : "length";
}

ob::OptimizationObjectivePtr makeObjective(const ob::SpaceInformationPtr& si,
                                           const TerrainPlanningContext& context,
                                           ObjectiveKind kind) {
  if (kind == ObjectiveKind::kLength) return std::make_shared<PlanarLengthObjective>(si);
  return std::make_shared<TerrainCostObjective>(si, context);
}

}  // namespace terranav
