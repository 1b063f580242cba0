#include "terranav/navigation/trajectory_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "terranav/core/error.hpp"

namespace terranav {

SpeedPath constantSpeed(const Path& path, double speed_mps) {
  SpeedPath t;
  t.poses = path;
  t.speeds_mps.assign(path.size(), speed_mps);
  if (!path.empty()) t.start = path.front();
  if (path.size() >= 2) t.start.yaw = std::atan2(path[1].y - path[0].y, path[1].x - path[0].x);
  return t;
}

SpeedPath timedPoses(const Path& poses, double dt_s) {
  TERRANAV_REQUIRE(std::isfinite(dt_s) && dt_s > 0.0, "check trajectory", "dt_s",
                   "must be positive", toText(dt_s));
  SpeedPath t;
  t.poses = poses;
  if (!poses.empty()) t.start = poses.front();
  const std::size_t n = poses.size();
  t.speeds_mps.resize(n, 0.0);
  for (std::size_t i = 0; i < n && n >= 2; ++i) {
    const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? i : i + 1;
    t.speeds_mps[i] = distance(poses[a], poses[b]) / ((b - a) * dt_s);
  }
  return t;
}

void TrajectoryCheckOptions::validate(const char* source) const {
  track.validate(source);
  TERRANAV_REQUIRE(std::isfinite(settle_s) && settle_s >= 0.0, source, "settle_s",
                   "must be zero or positive", toText(settle_s));
}

bool isPhysicalFailure(SimEventKind kind) {
  return kind == SimEventKind::kTipped || kind == SimEventKind::kSlid ||
         kind == SimEventKind::kStuck || kind == SimEventKind::kLeftMap;
}

std::string TrajectoryCheck::summary() const {
  std::map<std::string, int> counts;
  for (const SimEvent& e : events) ++counts[toString(e.kind)];
  std::string kinds;
  for (const auto& [kind, n] : counts)
    kinds += (kinds.empty() ? "" : ", ") + kind + (n > 1 ? " x" + std::to_string(n) : "");
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s, %s; min force angle %.3f rad (%s edge) at t=%.1f s",
                safe      ? "safe"
                : reached ? "unsafe"
                          : "did not reach the end",
                kinds.empty() ? "no events" : kinds.c_str(), min_stability_rad,
                toString(min_stability_edge), min_stability_time_s);
  std::string out = buf;
  if (first_unstable_edge) {
    std::snprintf(buf, sizeof buf, "; unstable first over the %s edge at t=%.1f s",
                  toString(*first_unstable_edge), first_unstable_time_s);
    out += buf;
  }
  return out;
}

std::vector<ExecutedStability> executedStability(const std::vector<PoseSample3>& samples,
                                                 const RobotParams& robot,
                                                 const BulletRobotParams& bullet) {
  const RobotParams model = bulletSupportRobot(robot, bullet);
  const double below = chassisCentreHeight(robot);
  std::vector<ExecutedStability> out;
  out.reserve(samples.size());
  const auto velocity = [&](std::size_t i) {
    return Eigen::Vector3d(samples[i].vx, samples[i].vy, samples[i].vz);
  };
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const PoseSample3& s = samples[i];
    Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
    frame.linear() = (Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(s.pitch, Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(s.roll, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    frame.translation() = Eigen::Vector3d(s.x, s.y, s.z);
    frame = frame * Eigen::Translation3d(0.0, 0.0, -below);  // chassis centre -> contact plane
    const RobotSupport support = robotSupport(model, frame);
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
    if (samples.size() >= 2) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 == samples.size() ? i : i + 1;
      const double dt = samples[b].time_s - samples[a].time_s;
      if (dt > 0.0) acceleration = (velocity(b) - velocity(a)) / dt;
    }
    const ForceAngleStability dynamic =
        forceAngleStability(support.polygon, support.com, standardGravity(), acceleration);
    out.push_back({s.time_s, dynamic.min_angle_rad, staticEdgeMargins(support).min_angle_rad,
                   dynamic.critical_edge});
  }
  return out;
}

TrajectoryCheck checkTrajectory(const PlantWorld& world, const SpeedPath& trajectory,
                                const TrajectoryCheckOptions& options) {
  options.validate();
  TERRANAV_REQUIRE(world.map != nullptr && world.robot != nullptr, "check trajectory", "world",
                   "needs a map and a robot", "");
  TERRANAV_REQUIRE(trajectory.poses.size() >= 2, "check trajectory", "poses", "needs at least two",
                   toText(static_cast<int>(trajectory.poses.size())));
  const auto plant = makePlant(PlantKind::kBullet, world, world.robot->driveLimits(),
                               trajectory.start, options.track.dt);
  const TrackResult track =
      trackPath(*plant, trajectory.poses, trajectory.speeds_mps, options.track);
  // Brake at the end: the stop is part of driving the trajectory.
  const int settle_steps = static_cast<int>(std::lround(options.settle_s / options.track.dt));
  for (int i = 0; i < settle_steps && !plant->failed(); ++i) plant->step({0.0, 0.0});

  TrajectoryCheck check;
  check.reached = track.reached;
  check.events = plant->events();
  check.executed = plant->trajectory3d();
  check.safe =
      check.reached && std::none_of(check.events.begin(), check.events.end(),
                                    [](const SimEvent& e) { return isPhysicalFailure(e.kind); });
  check.stability = executedStability(check.executed, *world.robot,
                                      world.bullet ? *world.bullet : BulletRobotParams{});
  check.min_stability_rad = INFINITY;
  check.min_static_margin_rad = INFINITY;
  for (const ExecutedStability& s : check.stability) {
    if (s.angle_rad < check.min_stability_rad) {
      check.min_stability_rad = s.angle_rad;
      check.min_stability_time_s = s.time_s;
      check.min_stability_edge = s.edge;
    }
    check.min_static_margin_rad = std::min(check.min_static_margin_rad, s.static_angle_rad);
    if (s.angle_rad < 0.0 && !check.first_unstable_edge) {
      check.first_unstable_edge = s.edge;
      check.first_unstable_time_s = s.time_s;
    }
  }
  return check;
}

}  // namespace terranav
