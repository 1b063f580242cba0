#pragma once
// The experiments of `bench physics` (physics_bench.hpp): single Bullet runs on ramps, the
// critical-angle search, the analytic limits beside them, and the paper's claims on sim_world.
// Private to the layer.

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "terranav/navigation/scenario.hpp"
#include "terranav/robot/robot_params.hpp"
#include "terranav/sim/bullet_world.hpp"

namespace terranav::physics {

/// How the robot faces the slope.
enum class Facing { kUphill, kDownhill, kAcross };
/// "uphill", "downhill", "sideways".
const char* toString(Facing facing);

/// One run on a plane of slope slope_rad.
struct RampRun {
  double slope_rad = 0.0;
  bool failed = false;
  std::string failure;  ///< kind of the first failure event ("" when none)
  double failure_time_s = 0.0;
  double max_tilt_rad = 0.0;  ///< largest tilt of the chassis from the terrain during the run
  double min_force_angle_rad = 0.0;  ///< over the executed states (standing: the static margin)
};

/// What the robot stands on: a heightfield plane of the slope, or flat ground with gravity
/// turned by the slope (a tilt table), the ground a heightfield or a static box.
enum class Ground { kRamp, kTiltHeightfield, kTiltBox };
/// "ramp", "tilt table, heightfield", "tilt table, box".
const char* toString(Ground ground);

/// A sweep: robot (with its Bullet parameters), facing, speed (0: standing, brakes on) and
/// ground (tilt tables: standing only).
struct SweepSpec {
  std::string name;  ///< e.g. "downhill, 0.25 m/s"
  Facing facing = Facing::kDownhill;
  double speed_mps = 0.0;
  BulletRobotParams bullet;
  Ground ground = Ground::kRamp;
};

/// The event rules of the sweeps: tipped once the chassis is 0.3 rad off the terrain for
/// 0.25 s, so a robot that tips forward onto its nose (0.42 rad, where its chassis catches it)
/// counts; the other rules as by default.
EventThresholds sweepThresholds();

/// 4 m x 4 m at 5 cm centred on the origin, rising along +x at slope_rad.
ElevationMap rampPlane(double slope_rad);

/// Runs the robot once on a plane of this slope.
RampRun runRamp(const RobotParams& robot, const SweepSpec& spec, double slope_rad);

/// The result of a critical-angle search.
struct CriticalAngle {
  double pass_rad = 0.0;  ///< steepest slope found without a failure
  double fail_rad = 0.0;  ///< gentlest slope found with one (NaN when none up to the scan's end)
  std::string failure;    ///< what happened at fail_rad
  std::vector<RampRun> runs;  ///< every run, in the order made
  /// The estimate: the middle of [pass, fail].
  double estimate() const { return 0.5 * (pass_rad + fail_rad); }
};

/// Coarse scan from `from` in steps of `step` up to `to`, then bisection between the last pass
/// and the first failure until they are `tolerance` apart.
CriticalAngle findCriticalAngle(const std::function<RampRun(double)>& run, double from, double to,
                                double step, double tolerance);

/// Analytic limits for a robot facing the slope as the sweep does, for the robot as Bullet
/// builds it (bulletSupportRobot): the robot's centre of mass and, sideways, the support at the
/// wheels' outer rims (track_width_m + wheel_width_m).
struct AnalyticLimits {
  double geometric_rad = 0.0;          ///< static: atan(d / h) about the downhill edge
  double with_acceleration_rad = 0.0;  ///< force angle with the run's acceleration and braking
  double friction_rad = 0.0;           ///< atan(mu)
  double friction_with_acceleration_rad = 0.0;  ///< traction for the acceleration too
  /// Facing downhill and braking: past the traction limit the robot still stops, only later.
  /// The slope where the extra braking distance v^2/2 (1/a_f - 1/a), a_f = g (mu cos s - sin s),
  /// reaches the slid rule's distance (EventThresholds::slide_distance_m); NaN otherwise.
  double braking_slide_rad = NAN;
};

/// The limits for a sweep; `acceleration_mps2` is the robot's speed-up and braking (0 standing).
AnalyticLimits analyticLimits(const RobotParams& robot, const SweepSpec& spec,
                              double acceleration_mps2);

/// One claim of the paper, tested.
struct ClaimResult {
  std::string claim;       ///< the paper's words
  std::string experiment;  ///< what was run
  std::string outcome;     ///< what happened
  bool reproduced = false;
};

/// The claims on the paper's world (scenarios/sim_world.yaml).
std::vector<ClaimResult> runClaims(const Scenario& world, bool quick);

/// Highest step (m) the robot drives up at 0.3 m/s from flat ground: [pass, fail] by bisection.
CriticalAngle findStepLimit(const RobotParams& robot, const BulletRobotParams& bullet,
                            double tolerance_m);

/// The chassis friction of the step search's slippery-chassis run (0.1 on the ground's 2).
constexpr double kSlipperyChassisFriction = 0.05;

}  // namespace terranav::physics
