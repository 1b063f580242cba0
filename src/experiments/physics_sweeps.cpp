// Ramp runs, the critical-angle search and the analytic limits of `bench physics`.

#include <algorithm>
#include <cmath>

#include "physics_runs.hpp"
#include "terranav/navigation/trajectory_check.hpp"
#include "terranav/robot/stability.hpp"

namespace terranav::physics {

const char* toString(Facing facing) {
  switch (facing) {
    case Facing::kUphill:
      return "uphill";
    case Facing::kDownhill:
      return "downhill";
    case Facing::kAcross:
      return "sideways";
  }
  return "?";
}

const char* toString(Ground ground) {
  switch (ground) {
    case Ground::kRamp:
      return "ramp";
    case Ground::kTiltHeightfield:
      return "tilt table, heightfield";
    case Ground::kTiltBox:
      return "tilt table, box";
  }
  return "?";
}

EventThresholds sweepThresholds() {
  EventThresholds t;
  t.tip_tilt_rad = 0.3;
  return t;
}

namespace {

constexpr double kStandS = 3.0;       // braked standing time
constexpr double kTiltSlideM = 0.03;  // tilt table: moved this far in the last second = slid

// Uphill faces +x; sideways faces -y, so the left side (+x) is uphill.
double yawOf(Facing f) {
  return f == Facing::kUphill ? 0.0 : f == Facing::kDownhill ? M_PI : -M_PI_2;
}

Eigen::Vector3d planeNormal(double slope_rad) {
  return Eigen::Vector3d(-std::sin(slope_rad), 0.0, std::cos(slope_rad));
}

double tiltOf(const PoseSample3& s, const Eigen::Vector3d& normal) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return std::acos(std::clamp(r.col(2).dot(normal), -1.0, 1.0));
}

// The run's failure: tipped when it tipped at all (a robot that starts to tip moves its chassis
// downhill, which the slide rule can see first), else the first failure event.
void noteFailure(const std::vector<SimEvent>& events, RampRun& run) {
  for (const SimEvent& e : events)
    if (isPhysicalFailure(e.kind) && (!run.failed || e.kind == SimEventKind::kTipped)) {
      run.failed = true;
      run.failure = toString(e.kind);
      run.failure_time_s = e.time_s;
      if (e.kind == SimEventKind::kTipped) return;
    }
}

SupportPlane planeOf(double slope_rad) {
  SupportPlane p;
  p.gradient = Eigen::Vector2d(std::tan(slope_rad), 0.0);
  return p;
}

// Braked on a ramp, or on a tilt table: flat ground (the heightfield, or a static box 1 mm above
// it) with gravity turned so that +x is uphill by slope_rad.
RampRun standOnRamp(const RobotParams& robot, const SweepSpec& spec, double slope_rad) {
  RampRun run;
  run.slope_rad = slope_rad;
  const Pose2 start{0.0, 0.0, yawOf(spec.facing)};
  const bool tilt = spec.ground != Ground::kRamp;
  std::vector<SolidBox> solids;
  if (spec.ground == Ground::kTiltBox) solids.push_back({{{-1.9, -1.9}, {1.9, 1.9}}, -0.2, 0.001});
  BulletWorld world(rampPlane(tilt ? 0.0 : slope_rad), solids, robot, start, spec.bullet,
                    sweepThresholds());
  if (tilt)
    world.setGravity(9.81 * Eigen::Vector3d(-std::sin(slope_rad), 0.0, -std::cos(slope_rad)));
  // The slide rule sees no downhill on flat ground: on a tilt table a slide is 3 cm in the last
  // second (as the rule's 3 cm with a 1 s memory; slow creep stays below).
  Eigen::Vector2d before_last_second = world.planarPose().position();
  const int chunks = static_cast<int>(kStandS / 0.05);
  for (int i = 0; i < chunks; ++i) {
    if (i == chunks - 20) before_last_second = world.planarPose().position();
    world.drive({0.0, 0.0}, 0.05);
    run.max_tilt_rad = std::max(run.max_tilt_rad, world.tiltFromTerrainRad());
  }
  noteFailure(world.events(), run);
  if (tilt && !run.failed &&
      (world.planarPose().position() - before_last_second).norm() > kTiltSlideM) {
    run.failed = true;
    run.failure = "slid";
    run.failure_time_s = kStandS;
  }
  run.min_force_angle_rad =
      staticEdgeMargins(robotSupportOnPlane(bulletSupportRobot(robot, spec.bullet),
                                            planeOf(slope_rad), start.yaw))
          .min_angle_rad;
  return run;
}

RampRun driveOnRamp(const RobotParams& robot, const SweepSpec& spec, double slope_rad) {
  RampRun run;
  run.slope_rad = slope_rad;
  const ElevationMap map = rampPlane(slope_rad);
  const double yaw = yawOf(spec.facing);
  const Eigen::Vector2d heading(std::cos(yaw), std::sin(yaw));
  const Path path{{-0.6 * heading.x(), -0.6 * heading.y(), yaw},
                  {0.6 * heading.x(), 0.6 * heading.y(), yaw}};
  TrajectoryCheckOptions options;
  options.track.time_limit_s = 1.2 / spec.speed_mps + 6.0;
  const EventThresholds thresholds = sweepThresholds();
  const TrajectoryCheck check = checkTrajectory({&map, nullptr, &robot, &spec.bullet, &thresholds},
                                                constantSpeed(path, spec.speed_mps), options);
  noteFailure(check.events, run);
  const Eigen::Vector3d normal = planeNormal(slope_rad);
  for (const PoseSample3& s : check.executed)
    run.max_tilt_rad = std::max(run.max_tilt_rad, tiltOf(s, normal));
  run.min_force_angle_rad = check.min_stability_rad;
  return run;
}

// Root of a function that is positive at lo and not at hi, by bisection.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Friction a state needs: tangential over normal part of the net force per unit mass.
double neededFriction(const Eigen::Vector3d& normal, const Eigen::Vector3d& acceleration) {
  const Eigen::Vector3d f = standardGravity() - acceleration;
  const double into = -f.dot(normal);
  return into > 0.0 ? (f + into * normal).norm() / into : INFINITY;
}

}  // namespace

ElevationMap rampPlane(double slope_rad) {
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = g.size_y = 80;
  g.origin = Eigen::Vector2d(-2.0, -2.0);
  ElevationMap map(g);
  const double rise = std::tan(slope_rad);
  for (int iy = 0; iy < g.size_y; ++iy)
    for (int ix = 0; ix < g.size_x; ++ix)
      map.at(ix, iy) = static_cast<float>(rise * g.cellCenter({ix, iy}).x());
  return map;
}

RampRun runRamp(const RobotParams& robot, const SweepSpec& spec, double slope_rad) {
  return spec.speed_mps > 0.0 ? driveOnRamp(robot, spec, slope_rad)
                              : standOnRamp(robot, spec, slope_rad);
}

CriticalAngle findCriticalAngle(const std::function<RampRun(double)>& run, double from, double to,
                                double step, double tolerance) {
  CriticalAngle c;
  c.pass_rad = 0.0;
  c.fail_rad = NAN;
  for (double s = from; s <= to + 1e-9; s += step) {
    c.runs.push_back(run(s));
    if (c.runs.back().failed) {
      c.fail_rad = s;
      c.failure = c.runs.back().failure;
      break;
    }
    c.pass_rad = s;
  }
  if (std::isnan(c.fail_rad)) return c;
  while (c.fail_rad - c.pass_rad > tolerance) {
    const double mid = 0.5 * (c.pass_rad + c.fail_rad);
    c.runs.push_back(run(mid));
    if (c.runs.back().failed) {
      c.fail_rad = mid;
      c.failure = c.runs.back().failure;
    } else {
      c.pass_rad = mid;
    }
  }
  return c;
}

AnalyticLimits analyticLimits(const RobotParams& robot, const SweepSpec& spec,
                              double acceleration_mps2) {
  const RobotParams model = bulletSupportRobot(robot, spec.bullet);
  const double yaw = yawOf(spec.facing);
  AnalyticLimits a;
  const double d =
      0.5 * (spec.facing == Facing::kAcross ? model.track_width_m : model.wheel_base_m);
  a.geometric_rad = std::atan(d / model.com_height_m);
  const double mu = spec.bullet.friction * spec.bullet.friction;
  a.friction_rad = std::atan(mu);
  // The run's worst phase: speeding up or braking at the acceleration limit, at its speed.
  const auto margin = [&](double slope) {
    double worst = INFINITY;
    for (double dv : {acceleration_mps2, -acceleration_mps2})
      worst = std::min(
          worst, stabilityAtState(model, planeOf(slope), {0, 0, yaw}, {spec.speed_mps, 0.0}, dv)
                     .dynamic.min_angle_rad);
    return worst;
  };
  a.with_acceleration_rad = bisect(margin, 0.0, M_PI_2 - 1e-6);
  const auto traction = [&](double slope) {
    const RobotSupport s = robotSupportOnPlane(model, planeOf(slope), yaw);
    double worst = 0.0;
    for (double dv : {acceleration_mps2, -acceleration_mps2})
      worst = std::max(worst, neededFriction(s.axes.col(2),
                                             planarAcceleration(s.axes, spec.speed_mps, 0.0, dv)));
    return mu - worst;
  };
  a.friction_with_acceleration_rad = bisect(traction, 0.0, M_PI_2 - 1e-6);
  if (spec.facing == Facing::kDownhill && spec.speed_mps > 0.0 && acceleration_mps2 > 0.0) {
    const double g = -standardGravity().z(), v = spec.speed_mps;
    const double allowed = sweepThresholds().slide_distance_m;
    const auto overrun_margin = [&](double slope) {
      const double decel = g * (mu * std::cos(slope) - std::sin(slope));
      if (decel >= acceleration_mps2) return allowed;
      if (decel <= 0.0) return -allowed;
      return allowed - 0.5 * v * v * (1.0 / decel - 1.0 / acceleration_mps2);
    };
    a.braking_slide_rad = bisect(overrun_margin, 0.0, a.friction_rad);
  }
  return a;
}

}  // namespace terranav::physics
