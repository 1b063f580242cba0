#pragma once
// The terrain model inside OMPL (DESIGN section 4): an SE2 space over the map, the validity
// predicate as a StateValidityChecker (with clearance), a motion validator that traces the
// heading-independent part exactly and samples the heading-dependent part every half cell or
// finer, a terrain OptimizationObjective and a planar path-length objective, both with
// admissible heuristics c_min * planar distance, and the grid planners as ompl::base::Planner.
// Costs depend on positions only (the SE2 distance's yaw part would make distance-based
// heuristics inadmissible, hence the planar ones). OMPL types stay in the ompl_* headers.

#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "terranav/core/pose.hpp"
#include "terranav/planners/global/grid_planner.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

class ConfigNode;

/// Pose of an SE2 state.
Pose2 toPose(const ompl::base::State* state);
/// Writes a pose into an SE2 state.
void fromPose(const Pose2& pose, ompl::base::State* state);

/// The validity predicate of a TerrainPlanningContext as an OMPL checker.
class TerrainValidityChecker : public ompl::base::StateValidityChecker {
 public:
  TerrainValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         const TerrainPlanningContext& context);
  bool isValid(const ompl::base::State* state) const override;
  /// Distance from the state's cell centre to the nearest untraversable cell centre (m).
  double clearance(const ompl::base::State* state) const override;

 private:
  const TerrainPlanningContext& context_;
};

/// Exact trace of the segment on the context's evalGrid, then the full predicate at poses
/// interpolated by the space every at most half a cell.
class TerrainMotionValidator : public ompl::base::MotionValidator {
 public:
  TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                         const TerrainPlanningContext& context);
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const TerrainPlanningContext& context_;
  double step_m_;
};

/// Terrain cost: motion cost = traceSegment cost on evalGrid (the integral of 1 + per-state
/// terrain cost per metre; a blocked segment is estimated at the largest per-metre cost, as
/// validity is checked by the motion validator); state cost = the per-metre cost at the state
/// (used by T-RRT).
class TerrainCostObjective : public ompl::base::OptimizationObjective {
 public:
  TerrainCostObjective(const ompl::base::SpaceInformationPtr& si,
                       const TerrainPlanningContext& context);
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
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
  explicit PlanarLengthObjective(const ompl::base::SpaceInformationPtr& si);
  ompl::base::Cost motionCost(const ompl::base::State* s1,
                              const ompl::base::State* s2) const override;
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                       const ompl::base::State* s2) const override;
};

/// Which objective a query optimises.
enum class ObjectiveKind { kTerrain, kLength };
/// "terrain" or "length"; InputError for anything else (source names where it came from).
ObjectiveKind parseObjective(const std::string& text, const std::string& source);
const char* toString(ObjectiveKind kind);

/// Grid A*, Theta* or Lazy Theta* as an OMPL planner over a copy of a cost grid (the context's
/// searchGrid, or the same mask at uniform cost for the length objective); the termination
/// condition is polled during the search. Needs a GoalState.
class GridOmplPlanner : public ompl::base::Planner {
 public:
  GridOmplPlanner(const ompl::base::SpaceInformationPtr& si, CostGrid grid,
                  GridAlgorithm algorithm);
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;

 private:
  CostGrid grid_;
  GridPlanner planner_;
  GridAlgorithm algorithm_;
};

/// SE2 space information over the map: bounds = the map rectangle, our checker and motion
/// validator, checking resolution half a cell. setup() has been called.
ompl::base::SpaceInformationPtr makeSpaceInformation(const TerrainPlanningContext& context);

/// The objective of a kind, with the planar cost-to-go heuristic c_min * distance to the goal
/// state's position.
ompl::base::OptimizationObjectivePtr makeObjective(const ompl::base::SpaceInformationPtr& si,
                                                   const TerrainPlanningContext& context,
                                                   ObjectiveKind kind);

/// Registered planner names: astar, thetastar, lazythetastar, rrtconnect, rrtstar,
/// informedrrtstar, bitstar, abitstar, aitstar, prmstar, lazyprmstar, fmtstar, bfmtstar,
/// lbtrrt, trrt, sst.
const std::vector<std::string>& plannerNames();
/// True for the grid planners (deterministic, one run is enough).
bool isGridPlanner(const std::string& name);

/// A planner by name; InputError listing the names when unknown. The grid planners search
/// the cost field of `objective`.
ompl::base::PlannerPtr makePlanner(const std::string& name,
                                   const ompl::base::SpaceInformationPtr& si,
                                   const TerrainPlanningContext& context,
                                   ObjectiveKind objective = ObjectiveKind::kTerrain);

/// Sets the planner's OMPL parameters from a YAML mapping {param: value}; an unknown
/// parameter or a value OMPL rejects is an InputError naming the file, key and valid names.
void applyPlannerParams(ompl::base::Planner& planner, const ConfigNode& params);

/// The benchmark's results in OMPL's .log format with a correct first line "OMPL version
/// 1.5.2" (Debian's OMPL_VERSION is empty, so saveResultsToStream alone writes "OMPL version ").
std::string benchmarkLogText(const ompl::tools::Benchmark& benchmark);

}  // namespace terranav
