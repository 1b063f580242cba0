#include "terranav/navigation/path_follower.hpp"

#include <chrono>
#include <cmath>

#include "terranav/core/error.hpp"
#include "terranav/navigation/path_window.hpp"
#include "terranav/sim/kinematic_simulator.hpp"

namespace terranav {

void FollowOptions::validate(const std::string& source) const {
  TERRANAV_REQUIRE(std::isfinite(dt) && dt > 0.0, source, "dt", "must be positive", toText(dt));
  TERRANAV_REQUIRE(max_steps > 0, source, "max_steps", "must be positive", toText(max_steps));
  TERRANAV_REQUIRE(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, source,
                   "goal_tolerance_m", "must be positive", toText(goal_tolerance_m));
  TERRANAV_REQUIRE(stuck_window_steps > 0, source, "stuck_window_steps", "must be positive",
                   toText(stuck_window_steps));
  TERRANAV_REQUIRE(blocked_steps_to_abort > 0, source, "blocked_steps_to_abort", "must be positive",
                   toText(blocked_steps_to_abort));
  TERRANAV_REQUIRE(std::isfinite(reference_length_m) && reference_length_m > 0.0, source,
                   "reference_length_m", "must be positive", toText(reference_length_m));
}

const char* toString(FollowStatus status) {
  switch (status) {
    case FollowStatus::kReached:
      return "reached";
    case FollowStatus::kTimeout:
      return "timeout";
    case FollowStatus::kStuck:
      return "stuck";
    case FollowStatus::kCollision:
      return "collision";
    case FollowStatus::kTipped:
      return "tipped";
  }
  return "?";
}

namespace {

void requireOnMap(const PoseValidity& validity, const NavTask& task) {
  const GridGeometry& geometry = validity.map().geometry();
  const std::string source = "task " + toText(task.id);
  TERRANAV_REQUIRE(geometry.contains(task.start.position()), source, "start", "is off the map",
                   toText(task.start.x) + " " + toText(task.start.y));
  TERRANAV_REQUIRE(geometry.contains(task.goal.position()), source, "goal", "is off the map",
                   toText(task.goal.x) + " " + toText(task.goal.y));
}

}  // namespace

FollowResult followTask(MppiController& controller, const PoseValidity& validity,
                        const NavTask& task, const FollowOptions& options) {
  options.validate();
  requireOnMap(validity, task);
  const auto plant =
      makePlant(PlantKind::kKinematic, {}, controller.params().limits, task.start, options.dt);
  return followTask(controller, validity, task, *plant, options);
}

FollowResult followTask(MppiController& controller, const PoseValidity& validity,
                        const NavTask& task, Plant& sim, const FollowOptions& options,
                        const Path* global_path) {
  options.validate();
  requireOnMap(validity, task);
  FollowResult result;
  StuckDetector stuck(options.stuck_window_steps, options.stuck_min_progress_m);
  result.control_time_s.reserve(static_cast<std::size_t>(options.max_steps));
  result.step_log.reserve(static_cast<std::size_t>(options.max_steps));
  // Reference: the straight line from the current pose to the goal. The authors resample it
  // every 0.1 m; the distance to that polyline of collinear points is the distance to the line
  // segment, so the two end points carry the same reference.
  Path reference(2);
  int blocked_run = 0;
  const auto check = [&](const Pose2& pose) {
    const PoseFault fault = validity.check(pose);
    if (fault != PoseFault::kNone) {
      if (result.unsafe_poses == 0) result.first_fault = toString(fault);
      ++result.unsafe_poses;
    }
    return fault == PoseFault::kNone;
  };
  result.start_valid = check(sim.pose());
  FollowStatus status = FollowStatus::kTimeout;
  double goal_distance = distance(sim.pose(), task.goal);
  bool ended = false;
  for (int step = 0; step < options.max_steps; ++step) {
    if (goal_distance <= options.goal_tolerance_m) {
      status = FollowStatus::kReached;
      ended = true;
      break;
    }
    Pose2 goal = task.goal;
    if (global_path != nullptr && global_path->size() >= 2) {
      reference = pathAhead(*global_path, sim.pose(), options.reference_length_m);
      if (distance(reference.back(), task.goal) > 1e-9) goal = reference.back();
    } else {
      reference.resize(2);
      reference[0] = sim.pose();
      reference[1] = task.goal;
      reference[1].yaw = std::atan2(task.goal.y - sim.pose().y, task.goal.x - sim.pose().x);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const MppiCommand command =
        controller.computeCommand(sim.pose(), sim.velocity(), reference, goal);
    const auto t1 = std::chrono::steady_clock::now();
    result.control_time_s.push_back(std::chrono::duration<double>(t1 - t0).count());
    if (command.status == MppiStatus::kAllCollision) {
      ++result.all_collision_steps;
      ++blocked_run;
    } else {
      blocked_run = 0;
    }
    sim.step(command.twist);
    const bool valid = check(sim.pose());
    goal_distance = distance(sim.pose(), task.goal);
    result.step_log.push_back(
        {command.twist, command.min_cost, command.collision_free, valid, goal_distance});
    stuck.update(goal_distance);
    if (blocked_run >= options.blocked_steps_to_abort) {
      status = FollowStatus::kCollision;
      ended = true;
      break;
    }
    if (sim.failed()) {
      status = FollowStatus::kTipped;
      ended = true;
      break;
    }
  }
  if (!ended && goal_distance <= options.goal_tolerance_m) status = FollowStatus::kReached;
  if (status == FollowStatus::kTimeout && stuck.stuck()) status = FollowStatus::kStuck;
  result.status = status;
  result.reached = status == FollowStatus::kReached;
  result.safe = result.reached && result.unsafe_poses == 0;
  result.trajectory = sim.trajectory();
  result.steps = sim.steps();
  result.sim_time_s = sim.steps() * options.dt;
  result.plant = sim.kind();
  result.trajectory3d = sim.trajectory3d();
  result.events = sim.events();
  result.path_length_m = pathLength(result.trajectory);
  result.final_distance_m = goal_distance;
  return result;
}

}  // namespace terranav
