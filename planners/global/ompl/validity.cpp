#include "terranav/planners/global/ompl/validity.hpp"

#include <algorithm>
#include <cmath>

#include "terranav/planners/global/ompl/state_space.hpp"

namespace ob = ompl::base;

namespace terranav {

TerrainValidityChecker::TerrainValidityChecker(const ob::SpaceInformationPtr& si,
                                               const TerrainPlanningContext& context)
    : ob::StateValidityChecker(si), context_(context) {
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool TerrainValidityChecker::isValid(const ob::State* state) const {
  return context_.isValid(toPose(state));
}

double TerrainValidityChecker::clearance(const ob::State* state) const {
  return context_.validity().clearance(planarPosition(state));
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
  const Eigen::Vector2d a = planarPosition(s1), b = planarPosition(s2);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m_)));
  bool ok = traceSegment(context_.evalGrid(), a, b).free && context_.isValid(toPose(s2));
  ob::State* tmp = si_->allocState();
  int last_ok = ok ? n : 0;
  // Heading-dependent checks (tip-over, chassis) at interpolated poses, half a cell apart.
  for (int k = 1; k < n; ++k) {
    si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / n, tmp);
    if (!context_.isValid(toPose(tmp))) {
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
        if (traceSegment(context_.evalGrid(), a, planarPosition(tmp)).free) break;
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

}  // namespace terranav
