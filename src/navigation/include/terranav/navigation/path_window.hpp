#pragma once
// The window of a global path that a local controller follows: the part ahead of the robot.

#include "terranav/core/pose.hpp"

namespace terranav {

/// The part of `path` ahead of `pose`: from the closest point on it, `length_m` metres on,
/// ending inside the segment where the length runs out; at most 60 vertices (the controllers'
/// reference capacity) unless the length is infinite. A path of fewer than two poses is returned
/// as it is.
Path pathAhead(const Path& path, const Pose2& pose, double length_m);

}  // namespace terranav
