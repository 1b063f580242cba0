#pragma once
// "Does this trajectory tip the robot over?": checkTrajectory replays a planned or executed
// trajectory on the Bullet robot with the pure-pursuit tracker (path_tracker.hpp) at the
// trajectory's own speeds, brakes at its end, and returns the physical events (sim_events.hpp),
// the force-angle stability (stability.hpp) of every executed state with its measured
// acceleration, and the executed 3D trajectory. It goes through the Bullet plant, so no Bullet
// type leaves src/sim.

#include <optional>
#include <string>
#include <vector>

#include "terranav/navigation/path_tracker.hpp"
#include "terranav/navigation/plant.hpp"
#include "terranav/robot/stability.hpp"

namespace terranav {

/// A trajectory to replay: where the robot starts, the poses to pass and the forward speed at
/// each (m/s).
struct SpeedPath {
  Pose2 start;
  Path poses;
  std::vector<double> speeds_mps;
};

/// A path driven at one speed, starting at its first point facing its first segment.
SpeedPath constantSpeed(const Path& path, double speed_mps);

/// Timed poses (an executed trajectory or a controller's plan, one pose every dt_s seconds) with
/// the speed between neighbours (central differences, one-sided at the ends); the robot starts at
/// the first pose with its yaw.
SpeedPath timedPoses(const Path& poses, double dt_s);

/// How a check runs.
struct TrajectoryCheckOptions {
  TrackOptions track;     ///< tracker settings (speed_mps unused: the trajectory's speeds are)
  double settle_s = 1.0;  ///< braked (within the acceleration limits) after the end, s

  void validate(const char* source = "check trajectory") const;
};

/// Force-angle stability of one executed state.
struct ExecutedStability {
  double time_s = 0.0;
  double angle_rad = 0.0;         ///< min over edges, with the state's acceleration
  double static_angle_rad = 0.0;  ///< the same without acceleration
  SupportEdge edge = SupportEdge::kFront;
};

/// What a check found.
struct TrajectoryCheck {
  bool reached = false;  ///< the tracker got within its tolerance of the last pose
  bool safe = false;     ///< reached, with no tipped, slid, stuck or left_map event
  std::vector<SimEvent> events;
  std::vector<PoseSample3> executed;         ///< one sample per control step, the start included
  std::vector<ExecutedStability> stability;  ///< per executed sample
  double min_stability_rad = 0.0;            ///< min over the executed states
  double min_stability_time_s = 0.0;         ///< when it happened
  SupportEdge min_stability_edge = SupportEdge::kFront;
  double min_static_margin_rad = 0.0;  ///< min of the static margin over the executed states
  /// The edge over which the force angle first went below zero, and when: the way the robot
  /// started to tip (the minimum may come later, from a robot tumbling on).
  std::optional<SupportEdge> first_unstable_edge;
  double first_unstable_time_s = 0.0;

  /// One line: outcome, events by kind, the minimum stability and when, the first unstable edge.
  std::string summary() const;
};

/// True for the events that make a run physically unsafe: tipped, slid, stuck, left_map.
bool isPhysicalFailure(SimEventKind kind);

/// Force-angle stability of executed states of the Bullet robot: the support rectangle under the
/// chassis as it stands (its attitude) with the Bullet model's support (bulletSupportRobot) and
/// the acceleration from the samples' velocities (central differences).
std::vector<ExecutedStability> executedStability(const std::vector<PoseSample3>& samples,
                                                 const RobotParams& robot,
                                                 const BulletRobotParams& bullet = {});

/// Replays `trajectory` on a fresh Bullet world of `world` with the robot's limits. Throws
/// InputError for an empty world, a trajectory of fewer than two poses, bad speeds, or a start
/// the Bullet world rejects.
TrajectoryCheck checkTrajectory(const PlantWorld& world, const SpeedPath& trajectory,
                                const TrajectoryCheckOptions& options = {});

}  // namespace terranav
