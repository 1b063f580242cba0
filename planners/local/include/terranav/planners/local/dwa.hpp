#pragma once
// Dynamic window approach (Fox, Burgard, Thrun 1997) with the critics of Nav2's DWB: the
// baseline of the paper's Table 2 (DWA on the map binarised by Slope-Traversability, unknown as
// untraversable, 0.25 m inflation). Per control step: sample a v_samples x w_samples grid of
// constant (v, w) over the dynamic window (current velocity +- acceleration limits x
// control_dt_s), roll each out for sim_time_s with DiffDriveModel, reject those with a state
// closer than robot_radius_m to a blocked cell or off the map, and return the admissible sample
// with the lowest sum of scale x critic. As in DWB (dwb_core's scoreTrajectory), the critics
// are not normalised: distances count in map cells and the obstacle cost in costmap units, so
// DWB's scales keep their meaning and their balance:
//   path_dist   distance of the trajectory's end to the local plan, cells
//   goal_dist   distance of the end to the local goal, cells (straight; DWB's wavefront
//               distance is the same on open ground)
//   path_align  path_dist of DWB's forward point (end + forward_point_distance_m along its
//               yaw), weighted by path_align_scale x resolution / 2 as DWB does; off within
//               forward_point_distance_m of the goal
//   goal_align  distance of the forward point to the local goal moved on by
//               forward_point_distance_m away from the robot (the nose, not the centre, is
//               drawn to it), cells
//   obstacle    inflation cost of the end state (DWB's BaseObstacle without sum_scores): 252 at
//               robot_radius_m from a blocked cell, falling linearly to 0 at robot_radius_m +
//               inflation_radius_m (253, inscribed, is the collision)
//   twirling    |w| of the sample, rad/s
// The local plan is the global path from the segment nearest the robot to the local goal,
// forward_prune_distance_m further along it (DWB's pruned, shortened plan). The goal's yaw is
// not a critic (no rotate-to-goal): the closed loop decides arrival.
//
// YAML (`dwa:` mapping, read strictly by readDwaParams; the limits are the robot's, not keys):
//   sim_time_s: 1.7                  forward simulation of each sample, s (> 0)
//   sim_dt_s: 0.1                    rollout step, s (> 0, at most sim_time_s)
//   control_dt_s: 0.1                control period that sets the dynamic window, s (> 0)
//   v_samples: 20                    linear velocity samples across the window (>= 1)
//   w_samples: 20                    angular velocity samples across the window (>= 1)
//   robot_radius_m: 0.15             inscribed radius used for collision, m (>= 0)
//   inflation_radius_m: 0.25         width of the obstacle cost band beyond the radius, m (>= 0)
//   path_align_scale: 32             critic weights (>= 0), Nav2's DWB defaults
//   goal_align_scale: 24
//   path_dist_scale: 32
//   goal_dist_scale: 24
//   obstacle_scale: 0.02
//   twirling_scale: 0
//   forward_point_distance_m: 0.325  look-ahead of the align critics, m (>= 0)
//   forward_prune_distance_m: 1.5    local plan length ahead of the robot, m (> 0)

#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "terranav/core/grid_geometry.hpp"
#include "terranav/core/pose.hpp"
#include "terranav/robot/diff_drive.hpp"
#include "terranav/terrain/terrain_analysis.hpp"

namespace terranav {

class ConfigNode;

/// DWA options; the defaults are Nav2's DWB setup for a 0.5 m/s robot.
struct DwaParams {
  DiffDriveLimits limits;            ///< the robot's velocity and acceleration limits
  double sim_time_s = 1.7;           ///< forward simulation of each (v, w) sample
  double sim_dt_s = 0.1;             ///< rollout step
  double control_dt_s = 0.1;         ///< dynamic window = current +- acc limits * control_dt
  int v_samples = 20;                ///< linear velocity samples across the window
  int w_samples = 20;                ///< angular velocity samples across the window
  double robot_radius_m = 0.15;      ///< a state closer than this to a blocked cell collides
  double inflation_radius_m = 0.25;  ///< obstacle cost band beyond robot_radius_m
  /// Critic weights, Nav2's DWB defaults (per cell of distance, per costmap cost unit).
  double path_align_scale = 32.0, goal_align_scale = 24.0, path_dist_scale = 32.0,
         goal_dist_scale = 24.0, obstacle_scale = 0.02, twirling_scale = 0.0;
  double forward_point_distance_m = 0.325;  ///< DWB's alignment look-ahead point
  /// Local plan length ahead of the robot: DWB's forward_prune_distance (2 m) capped by half
  /// its usual 3 m local costmap.
  double forward_prune_distance_m = 1.5;

  /// Throws InputError naming source, key and value for non-finite or impossible values.
  void validate(const std::string& source = "dwa") const;
};

/// Reads a `dwa:` mapping strictly (unknown keys list the valid ones); missing keys keep
/// `defaults`. The limits are not keys: they are the robot's (RobotParams::driveLimits).
DwaParams readDwaParams(const ConfigNode& node, const DwaParams& defaults = {});
/// The `dwa:` mapping in the layout readDwaParams reads, each line prefixed by `indent`.
void writeDwaParams(const DwaParams& params, std::ostream& out, const std::string& indent);

/// Outcome of one control step.
enum class DwaStatus {
  kOk,                 ///< at least one admissible sample
  kNoValidTrajectory,  ///< every sample collides (or no map is set): stop command returned
};

/// "ok" or "no_valid_trajectory".
const char* toString(DwaStatus status);

/// Command and diagnostics of one control step.
struct DwaCommand {
  Twist twist;                        ///< the best sample's (v, w); (0, 0) when none is valid
  DwaStatus status = DwaStatus::kOk;  ///< whether any sample was admissible
  double best_score = 0.0;            ///< the chosen sample's sum of scale x critic
  int valid_samples = 0;              ///< collision-free samples of this step
};

/// DWA controller. The rollout batch is allocated in the constructor and the path buffers keep
/// their capacity, so a control step allocates nothing once the longest path has been seen.
/// Deterministic: the same inputs give the same command. One instance per thread of use.
class DwaController {
 public:
  /// Throws InputError for invalid params.
  explicit DwaController(const DwaParams& params);

  /// Sets the obstacle map: free_mask(ix, iy) == 1 for a free cell, 0 for a blocked one
  /// (unknown must already be blocked); cells outside the geometry count as blocked. Computes
  /// the exact distance transform once. Throws InputError if the sizes disagree.
  void setMap(const GridGeometry& geometry, const MaskLayer& free_mask);
  /// One control step from `pose` moving at `current`, following `global_path` (>= 1 pose,
  /// map frame) to `goal` (its end; appended when the path stops short of it).
  DwaCommand computeCommand(const Pose2& pose, const Twist& current, const Path& global_path,
                            const Pose2& goal);
  /// The parameters in use.
  const DwaParams& params() const { return params_; }

 private:
  /// The global path as segments a + s d, the local plan's part of it, and the local goal.
  struct PathWindow {
    std::vector<float> ax, ay, dx, dy, inv_len2, length_m;
    int first = 0, end = 0;                  ///< local plan: segments [first, end)
    float goal_x = 0.0f, goal_y = 0.0f;      ///< local goal, forward_prune_distance_m ahead
    float target_x = 0.0f, target_y = 0.0f;  ///< goal-align target (see goal_align above)
  };
  /// Sets this step's window and fills the batch with each sample's constant (v, w).
  void fillSamples(const Twist& current);
  /// Sample k's (v, w): row k / w_samples of the v grid, column k % w_samples of the w grid.
  Twist sampleTwist(int k, const Twist& current) const;
  /// Builds the segments, the local plan window, the local goal and the goal-align target.
  void preparePath(const Pose2& pose, const Path& global_path, const Pose2& goal);
  /// Nearest local plan segment to (x, y), the distance to it and the projection's s in [0, 1].
  int nearestSegment(float x, float y, float& to_path_m, float& s) const;
  /// Lower bound of the distance from (x, y) to the nearest blocked cell; -inf off the map.
  float clearance(float x, float y) const;
  /// Sample k's sum of scale x critic, or +inf when its trajectory collides.
  double scoreSample(int k, bool path_align_enabled) const;

  DwaParams params_;
  DiffDriveModel model_;
  Twist window_lo_, window_hi_;  ///< corners of this step's dynamic window
  RolloutBatch batch_;
  GridGeometry geometry_;
  MaskLayer padded_free_;        ///< the map with a ring of blocked cells around it
  Eigen::MatrixXf padded_dist_;  ///< distance transform of padded_free_, m
  PathWindow path_;
};

}  // namespace terranav
