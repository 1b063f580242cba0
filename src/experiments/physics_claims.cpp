// The paper's claims about its robot ("Experiments in Simulation"), tested on sim_world.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "physics_runs.hpp"
#include "terranav/navigation/trajectory_check.hpp"

namespace terranav::physics {
namespace {

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, format, a, b, c);
  return buf;
}

const SimEvent* firstFailure(const std::vector<SimEvent>& events) {
  for (const SimEvent& e : events)
    if (isPhysicalFailure(e.kind)) return &e;
  return nullptr;
}

std::string eventsText(const std::vector<SimEvent>& events) {
  std::string s;
  for (const SimEvent& e : events) {
    const std::string one = std::string(toString(e.kind)) + fmt(" at %.1f s", e.time_s);
    if (s.find(toString(e.kind)) == std::string::npos) s += (s.empty() ? "" : ", ") + one;
  }
  return s.empty() ? "no events" : s;
}

// The claims judge tipping as the sweeps do (sweepThresholds): a robot caught by its chassis on
// its nose or tail has tipped.
const EventThresholds kThresholds = sweepThresholds();

PlantWorld worldOf(const Scenario& w) {
  return {&w.map, &w.solids, &w.robot, nullptr, &kThresholds};
}

TrajectoryCheck drive(const Scenario& w, const Path& path, double speed,
                      double time_limit_s = 0.0) {
  TrajectoryCheckOptions options;
  options.track.time_limit_s = time_limit_s;
  return checkTrajectory(worldOf(w), constantSpeed(path, speed), options);
}

// Up the 0.12 rad ramp onto the platform (route waypoints 0 -> 1).
ClaimResult gentleRamp(const Scenario& w) {
  ClaimResult c;
  c.claim = "climbs the 0.12 rad ramp onto the 0.4 m platform";
  c.experiment = "route segment 1 (ground to platform) at 0.25 and 0.5 m/s";
  c.reproduced = true;
  for (double v : {0.25, 0.5}) {
    const TrajectoryCheck t = drive(w, {w.route[0], w.route[1]}, v);
    const double z = t.executed.back().z;
    const bool up = t.safe && z > 0.4 + chassisCentreHeight(w.robot) - 0.02;
    c.reproduced = c.reproduced && up;
    c.outcome += (c.outcome.empty() ? "" : "; ") + fmt("%.2f m/s: ", v) +
                 (up ? "on the platform" : "not on the platform") +
                 fmt(" (chassis z %.2f m), ", z) + eventsText(t.events);
  }
  return c;
}

// Tipped or slid: what the claim is about (stuck or chassis contact are not).
const SimEvent* tipOrSlide(const std::vector<SimEvent>& events) {
  for (const SimEvent& e : events)
    if (e.kind == SimEventKind::kTipped || e.kind == SimEventKind::kSlid) return &e;
  return nullptr;
}

// A 0.59 rad plane rising along +x: the steep ramp without its ends.
ElevationMap steepPlane() { return rampPlane(0.59); }

std::string steepClaim(bool up) {
  return std::string("tips over (or slides) on the 0.59 rad ramp, driven ") + (up ? "up" : "down");
}

// Through the tracker at 0.25 and 0.5 m/s, within the robot's acceleration limit: on sim_world
// (the ramp x 1.5 (platform edge, 0.4 m) .. 2.097 (ground), y 1.0 .. 2.0, with its ends) or on
// the plane.
ClaimResult steepRampTracked(const Scenario& w, bool on_world, bool up) {
  ClaimResult c;
  c.claim = steepClaim(up);
  const ElevationMap plane = steepPlane();
  Path path;
  if (on_world) {
    const Pose2 ground{3.0, 1.5, 0.0}, platform{1.0, 1.5, 0.0};
    path = up ? Path{ground, platform} : Path{platform, ground};
    c.experiment = std::string("sim_world, tracker ") +
                   (up ? "from the ground onto the platform" : "from the platform to the ground");
  } else {
    const Pose2 low{-0.6, 0.0, 0.0}, high{0.6, 0.0, 0.0};
    path = up ? Path{low, high} : Path{high, low};
    c.experiment = std::string("0.59 rad plane, tracker 1.2 m ") + (up ? "up" : "down");
  }
  c.experiment += " at 0.25 and 0.5 m/s within 1 m/s^2";
  const PlantWorld world =
      on_world ? worldOf(w) : PlantWorld{&plane, nullptr, &w.robot, nullptr, &kThresholds};
  for (double v : {0.25, 0.5}) {
    const TrajectoryCheck t = checkTrajectory(world, constantSpeed(path, v));
    c.reproduced = c.reproduced || tipOrSlide(t.events) != nullptr;
    c.outcome += (c.outcome.empty() ? "" : "; ") + fmt("%.2f m/s: ", v) + eventsText(t.events) +
                 fmt(", min force angle %.2f rad", t.min_stability_rad);
  }
  return c;
}

// A step command on the ramp itself: up from rest at 0.5 m/s at once, or down at 0.25 m/s and
// then braked at once.
ClaimResult steepRampStep(const Scenario& w, bool on_world, bool up) {
  ClaimResult c;
  c.claim = steepClaim(up);
  const Pose2 start = on_world ? Pose2{up ? 1.8 : 1.7, 1.5, up ? M_PI : 0.0}
                               : Pose2{up ? -0.6 : 0.6, 0.0, up ? 0.0 : M_PI};
  c.experiment = std::string(on_world ? "sim_world" : "0.59 rad plane") +
                 ", from rest on the ramp " +
                 (up ? "facing uphill, a step to 0.5 m/s"
                     : "facing downhill, 0.25 m/s for 0.6 s, then a step to 0");
  const ElevationMap plane = steepPlane();
  const std::vector<SolidBox> none;
  BulletWorld world(on_world ? w.map : plane, on_world ? w.solids : none, w.robot, start, {},
                    kThresholds);
  if (up) {
    world.drive({0.5, 0.0}, 2.0);
  } else {
    world.drive({0.25, 0.0}, 0.6);
    world.drive({0.0, 0.0}, 2.0);
  }
  c.reproduced = tipOrSlide(world.events()) != nullptr;
  c.outcome = eventsText(world.events());
  return c;
}

// Each brick, approached head-on across its 20 cm side at 0.5 m/s from 0.7 m before its centre.
std::vector<ClaimResult> bricks(const Scenario& w) {
  std::vector<ClaimResult> out;
  for (const SolidBox& s : w.solids) {
    const Eigen::Vector2d size = s.footprint.max - s.footprint.min;
    if (s.top_m > 0.3 || size.x() * size.y() > 0.1) continue;  // the platform and the ledge
    const Eigen::Vector2d centre = 0.5 * (s.footprint.min + s.footprint.max);
    const Eigen::Vector2d across =
        size.x() < size.y() ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
    const Eigen::Vector2d a = centre - 0.7 * across, b = centre + 0.7 * across;
    const TrajectoryCheck t = drive(w, {{a.x(), a.y(), 0}, {b.x(), b.y(), 0}}, 0.5, 8.0);
    // Passed when the chassis centre got beyond the brick's far face.
    double furthest = -INFINITY;
    for (const PoseSample3& p : t.executed)
      furthest = std::max(furthest, (Eigen::Vector2d(p.x, p.y) - centre).dot(across));
    const double half = 0.5 * (size.x() < size.y() ? size.x() : size.y());
    ClaimResult c;
    c.claim = fmt("a %.0f cm brick stops the robot", 100.0 * s.top_m);
    c.experiment =
        fmt("head-on at 0.5 m/s across the brick at (%.2f, %.2f)", centre.x(), centre.y());
    c.reproduced = !t.reached && furthest < half;
    c.outcome = std::string(c.reproduced ? "stopped" : "passed") +
                fmt(", chassis centre %.2f m from the brick's centre, ", furthest) +
                eventsText(t.events);
    out.push_back(c);
  }
  return out;
}

// Along the platform across the ledge and the pit (route waypoints 1 -> 2).
ClaimResult ledgeAndPit(const Scenario& w) {
  ClaimResult c;
  c.claim = "passes the 1.5 cm ledge and the 2.5 cm pit (with significant swing)";
  c.experiment = "route segment 2 (along the platform) at 0.25 and 0.5 m/s";
  c.reproduced = true;
  for (double v : {0.25, 0.5}) {
    const TrajectoryCheck t = drive(w, {w.route[1], w.route[2]}, v);
    double lo = INFINITY, hi = -INFINITY;
    for (const PoseSample3& p : t.executed)
      if (p.x > -0.8 && p.x < 0.8) {  // over the ledge (x -0.20) and the pit (x 0.30 .. 0.60)
        lo = std::min(lo, p.pitch);
        hi = std::max(hi, p.pitch);
      }
    c.reproduced = c.reproduced && t.safe;
    c.outcome += (c.outcome.empty() ? "" : "; ") + fmt("%.2f m/s: ", v) +
                 (t.safe ? "passed" : "not passed") +
                 fmt(", pitch %.2f .. %.2f rad over them, ", lo, hi) + eventsText(t.events);
  }
  return c;
}

}  // namespace

std::vector<ClaimResult> runClaims(const Scenario& w, bool quick) {
  std::vector<ClaimResult> out;
  out.push_back(gentleRamp(w));
  for (bool on_world : {true, false})
    for (bool up : {false, true}) {
      out.push_back(steepRampTracked(w, on_world, up));
      out.push_back(steepRampStep(w, on_world, up));
    }
  for (ClaimResult& c : bricks(w)) {
    out.push_back(c);
    if (quick) break;
  }
  out.push_back(ledgeAndPit(w));
  return out;
}

CriticalAngle findStepLimit(const RobotParams& robot, const BulletRobotParams& bullet,
                            double tolerance_m) {
  GridGeometry g;
  g.resolution = 0.02;
  g.size_x = 150;
  g.size_y = 60;
  g.origin = Eigen::Vector2d(-0.5, -0.6);
  const auto run = [&](double h) {
    ElevationMap map = makeFlatMap(g, 0.0);
    const Box2 step{{0.5, -0.6}, {2.5, 0.6}};
    const auto ground = heightRangeIn(map, step);
    drawBox(map, step, h, HeightCombine::kMax);
    std::vector<SolidBox> solids;
    if (auto s = solidOfBox(map, step, *ground, 0.002)) solids.push_back(*s);
    TrajectoryCheckOptions options;
    options.track.time_limit_s = 8.0;  // 4 s to the end; blocked runs need no more
    const TrajectoryCheck t = checkTrajectory(
        {&map, &solids, &robot, &bullet}, constantSpeed({{0, 0, 0}, {1.2, 0, 0}}, 0.3), options);
    RampRun r;
    r.slope_rad = h;
    r.failed = !t.reached;
    if (const SimEvent* f = firstFailure(t.events)) r.failure = toString(f->kind);
    return r;
  };
  return findCriticalAngle(run, 0.005, 0.06, 0.005, tolerance_m);
}

}  // namespace terranav::physics
