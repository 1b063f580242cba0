#pragma once
// The validity predicate inside OMPL: a StateValidityChecker (with clearance) and a motion
// validator that traces the heading-independent part exactly and samples the heading-dependent
// part every half cell or finer.

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

/// The validity predicate of a TerrainPlanningContext as an OMPL checker.
class TerrainValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// Keeps a reference to `context` (it must outlive the checker).
  TerrainValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         const TerrainPlanningContext& context);
  /// The full pose predicate at the state.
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
  /// Keeps a reference to `context` (it must outlive the validator).
  TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                         const TerrainPlanningContext& context);
  /// Whether the whole motion s1 -> s2 is valid.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// The same, with the last valid state and its fraction of the motion when it is not.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last_valid) const override;

 private:
  const TerrainPlanningContext& context_;
  double step_m_;
};

}  // namespace terranav
