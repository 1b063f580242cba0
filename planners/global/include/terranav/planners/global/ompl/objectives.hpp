#pragma once
// Optimisation objectives over the terrain: the terrain path integral and the planar path
// length, both with admissible heuristics c_min * planar distance, and the rise of the terrain
// cost per metre that T-RRT tests its transitions on.

#include <string>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "terranav/planners/global/grid/cost_grid.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

/// Terrain cost: motion cost = traceSegment cost on evalGrid (the integral of 1 + per-state
/// terrain cost per metre; a blocked segment is estimated at the largest per-metre cost, as
/// validity is checked by the motion validator); state cost = the per-metre cost at the state
/// (used by T-RRT).
class TerrainCostObjective : public ompl::base::OptimizationObjective {
 public:
  /// Keeps a reference to `context` (it must outlive the objective).
  TerrainCostObjective(const ompl::base::SpaceInformationPtr& si,
                       const TerrainPlanningContext& context);
  /// The per-metre cost of the state's cell (+inf off the grid).
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// The exact segment integral (never below motionCostHeuristic).
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  /// c_min * planar distance: a lower bound of motionCost, and equal to it (not above by
  /// rounding) where the segment's cost is c_min per metre.
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
  /// Direct sampling of the path-length ellipse: with c_min >= 1 every path of terrain cost c
  /// is at most c long, so the ellipse holds the terrain-informed set. (OMPL's default rejection
  /// sampler never returns once the best cost equals the heuristic, e.g. a straight path.)
  ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ompl::base::ProblemDefinitionPtr& problem, unsigned int max_calls) const override;

 private:
  const TerrainPlanningContext& context_;
  double c_max_ = 1.0;  ///< largest per-metre cost (estimate for blocked segments)
};

/// Planar path length (x, y only). Keeps OMPL's direct informed sampler for Informed RRT*.
class PlanarLengthObjective : public ompl::base::PathLengthOptimizationObjective {
 public:
  /// The objective with the planar cost-to-go heuristic.
  explicit PlanarLengthObjective(const ompl::base::SpaceInformationPtr& si);
  /// Planar distance of the motion.
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  /// Planar distance of the motion (exact).
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
};

/// The per-metre terrain cost of the state's cell as a mechanical-work objective: motions cost
/// only their rise in terrain cost (plus OMPL's tiny length weight). T-RRT's transition test.
class TerrainWorkObjective : public ompl::base::MechanicalWorkOptimizationObjective {
 public:
  /// Keeps a reference to `grid` (it must outlive the objective).
  TerrainWorkObjective(const ompl::base::SpaceInformationPtr& si, const CostGrid& grid);
  /// The per-metre cost of the state's cell (+inf off the grid).
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;

 private:
  const CostGrid& grid_;
};

/// Which objective a query optimises.
enum class ObjectiveKind { kTerrain, kLength };
/// "terrain" or "length"; InputError for anything else (source names where it came from).
ObjectiveKind parseObjective(const std::string& text, const std::string& source);
/// "terrain" or "length".
const char* toString(ObjectiveKind kind);

/// The objective of a kind, with the planar cost-to-go heuristic c_min * distance to the goal
/// state's position.
ompl::base::OptimizationObjectivePtr makeObjective(const ompl::base::SpaceInformationPtr& si,
                                                   const TerrainPlanningContext& context,
                                                   ObjectiveKind kind);

}  // namespace terranav
