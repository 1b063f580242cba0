#include "terranav/planners/global/ompl/state_space.hpp"

#include <cmath>

#include <ompl/base/spaces/SE2StateSpace.h>

#include "terranav/planners/global/ompl/validity.hpp"

namespace ob = ompl::base;

namespace terranav {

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

Eigen::Vector2d planarPosition(const ob::State* state) {
  const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY()};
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

}  // namespace terranav
