#pragma once
// The SE2 state space over the map and the conversions between its states and poses.
// Costs depend on positions only (the SE2 distance's yaw part would make distance-based
// heuristics inadmissible), hence planarPosition.

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/State.h>
#include <Eigen/Core>

#include "terranav/core/pose.hpp"
#include "terranav/planners/global/terrain_planning.hpp"

namespace terranav {

/// Pose of an SE2 state.
Pose2 toPose(const ompl::base::State* state);
/// Writes a pose into an SE2 state.
void fromPose(const Pose2& pose, ompl::base::State* state);
/// Position (x, y) of an SE2 state.
Eigen::Vector2d planarPosition(const ompl::base::State* state);

/// SE2 space information over the map: bounds = the map rectangle, our checker and motion
/// validator, checking resolution half a cell. setup() has been called.
ompl::base::SpaceInformationPtr makeSpaceInformation(const TerrainPlanningContext& context);

}  // namespace terranav
