#pragma once
// One path-following run under the authors' protocol (authors-experiments/README.md): the
// kinematic unicycle at dt 0.1 s, the reference = the straight line from the robot's current
// pose to the goal rebuilt every step, success = within 0.3 m of the goal in at most 1000 steps.
// Each executed pose is also checked with the shared pose-validity predicate, for safe success.

#include <string>
#include <vector>

#include "terranav/core/pose.hpp"
#include "terranav/navigation/plant.hpp"
#include "terranav/planners/local/mppi.hpp"
#include "terranav/robot/pose_validity.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {

/// Protocol of a run; defaults are the authors' (config_*.xml: step_dt, steps, goal_delta).
struct FollowOptions {
  double dt = 0.1;                ///< control period and simulator step, s
  int max_steps = 1000;           ///< steps before a timeout
  double goal_tolerance_m = 0.3;  ///< success radius
  int stuck_window_steps = 200;   ///< no progress of stuck_min_progress_m within this: stuck
  double stuck_min_progress_m = 0.1;
  int blocked_steps_to_abort = 30;  ///< consecutive all-collision steps that end the run
  double reference_length_m = 3.0;  ///< with a global path: the part ahead given to MPPI

  void validate(const std::string& source = "follow") const;
};

/// How a run ended.
enum class FollowStatus {
  kReached,    ///< within the goal tolerance
  kTimeout,    ///< max_steps used while still making progress
  kStuck,      ///< no progress over the stuck window (a local minimum)
  kCollision,  ///< the controller found every sample in collision and stopped the robot
  kTipped,     ///< the plant tipped over or left the map (Bullet plant only)
};

/// Lower-case name ("reached", "timeout", "stuck", "collision", "tipped").
const char* toString(FollowStatus status);

/// One control step of a run.
struct FollowStep {
  Twist command;                 ///< what the controller sent (the plant limits it further)
  double min_cost = 0.0;         ///< the lowest sample cost MPPI saw
  int collision_free = 0;        ///< MPPI samples free of collision
  bool valid = true;             ///< the pose after the step passes the validity predicate
  double goal_distance_m = 0.0;  ///< after the step
};

/// Everything a run produced.
struct FollowResult {
  FollowStatus status = FollowStatus::kTimeout;
  bool reached = false;
  bool safe = false;  ///< reached and every executed pose valid
  Path trajectory;    ///< start and the pose after every step
  int steps = 0;
  double path_length_m = 0.0;
  double sim_time_s = 0.0;
  double final_distance_m = 0.0;
  int unsafe_poses = 0;                ///< executed poses failing the validity predicate
  std::string first_fault;             ///< fault of the first invalid pose ("" if none)
  int all_collision_steps = 0;         ///< control steps that returned the stop status
  std::vector<double> control_time_s;  ///< wall time of each control computation
  std::vector<FollowStep> step_log;    ///< one per control step (trajectory[i + 1] is its pose)
  bool start_valid = true;             ///< the start pose passes the validity predicate
  PlantKind plant = PlantKind::kKinematic;
  std::vector<PoseSample3> trajectory3d;  ///< executed 3D trajectory (Bullet plant)
  std::vector<SimEvent> events;           ///< physical events (Bullet plant)
};

/// Runs one task with a controller. Throws InputError if the start or the goal is off the map
/// (naming the task id); never throws inside the loop.
FollowResult followTask(MppiController& controller, const PoseValidity& validity,
                        const NavTask& task, const FollowOptions& options = {});

/// Same on a given plant, which must start at the task's start; the run also ends when the
/// plant fails physically (FollowStatus::kTipped). With a `global_path` (>= 2 poses, from the
/// task's start to its goal) the reference is the part of it ahead of the robot
/// (options.reference_length_m, path_window.hpp) and the goal MPPI scores against is that part's
/// end, instead of the straight line to the task's goal.
FollowResult followTask(MppiController& controller, const PoseValidity& validity,
                        const NavTask& task, Plant& plant, const FollowOptions& options = {},
                        const Path* global_path = nullptr);

}  // namespace terranav
