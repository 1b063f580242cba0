#pragma once
// Model Predictive Path Integral control (Williams et al. 2016; paper, "Path Following") for a
// differential-drive robot. Optimizer only: the motion model is DiffDriveModel and the critics
// are TrajectoryCost, so adding a cost term never touches this file. Per control step and
// iteration: sample K control sequences around the mean (vectorised normal noise), clamp them to
// velocity and acceleration limits, roll them out, score them, and replace the mean with the
// softmax-weighted average w_k = exp(-(S_k - min S) / temperature) / sum. Batches are
// samples x steps Eigen arrays allocated once; a control step allocates nothing.

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "terranav/core/pose.hpp"
#include "terranav/core/random.hpp"
#include "terranav/costs/trajectory_cost.hpp"
#include "terranav/robot/diff_drive.hpp"

namespace terranav {

class ConfigNode;

/// MPPI options; YAML keys follow Nav2's MPPI controller where the meaning is the same.
struct MppiParams {
  int batch_size = 200;       ///< K samples
  int time_steps = 50;        ///< T steps per rollout
  int iteration_count = 3;    ///< optimisation iterations per control step
  double model_dt = 0.1;      ///< rollout step, s
  double temperature = 0.25;  ///< softmax temperature lambda
  double vx_std = 0.1;        ///< noise std of v, m/s
  double wz_std = 0.5;        ///< noise std of w, rad/s
  DiffDriveLimits limits;     ///< the robot's velocity and acceleration limits
  bool warm_start = true;     ///< shift the previous optimal sequence by one step
  /// On a cold start, replace the first samples of the first iteration by constant-control
  /// sequences (v in {v_max, v_max / 2}, w in {0, +-0.1, +-0.3, +-0.6, +-1} w_max).
  bool predefined_cold_start = true;
  /// Use the constant-control sequences in the first iteration of every control step, not only
  /// on a cold start (explicit exploration of turn rates; white noise averages out over T).
  bool predefined_every_step = false;
  /// Keep the current mean sequence (zero noise) as sample 0 of every iteration.
  bool include_mean_sample = false;
  /// When the robot's own state is a collision (it drove next to an edge that the map has only
  /// now seen), let samples leave it: their leading collision states within this distance (m)
  /// of the robot, and no closer to an untraversable cell, do not count (CostContext::escape_m).
  /// Never from a state on an untraversable cell. 0: off, every sample collides and the robot
  /// stops.
  double escape_distance = 0.0;
  int threads = 1;  ///< sample blocks rolled out and scored in parallel (1 = single thread)
  std::uint64_t seed = 1;

  /// Throws InputError naming source and key for non-positive sizes, temperature <= 0, NaN or
  /// negative noise, or invalid limits.
  void validate(const std::string& source = "mppi") const;
};

/// Reads an `mppi:` mapping strictly; missing keys keep `defaults`. The limits are not keys:
/// they are the robot's (RobotParams::driveLimits).
MppiParams readMppiParams(const ConfigNode& node, const MppiParams& defaults = {});
/// The `mppi:` mapping in the layout readMppiParams reads, each line prefixed by `indent`.
void writeMppiParams(const MppiParams& params, std::ostream& out, const std::string& indent);

/// Outcome of one control step.
enum class MppiStatus {
  kOk,            ///< at least one collision-free sample
  kAllCollision,  ///< every sample collides: stop command returned
};

/// Command and diagnostics of one control step.
struct MppiCommand {
  Twist twist;
  MppiStatus status = MppiStatus::kOk;
  double min_cost = 0.0;   ///< lowest sample cost of the last iteration
  int collision_free = 0;  ///< collision-free samples in the last iteration
  bool escaping = false;   ///< the robot's state was a collision, and samples leave it
};

/// MPPI controller with preallocated batches; one instance per thread of use.
class MppiController {
 public:
  /// Keeps a reference to `cost` (shared, immutable). Throws InputError for invalid params.
  MppiController(const TrajectoryCost& cost, const MppiParams& params);
  ~MppiController();
  MppiController(const MppiController&) = delete;
  MppiController& operator=(const MppiController&) = delete;

  const MppiParams& params() const { return params_; }
  /// Scores with `cost` from now on (a new map in a closed loop), keeping the optimal sequence
  /// for the warm start. Reallocates the scoring scratch: not for the hot loop.
  void setCost(const TrajectoryCost& cost);

  /// Forgets the optimal sequence (next step is a cold start) and reseeds the noise.
  void reset(std::uint64_t seed);
  /// One control step from `pose` moving at `current` towards `goal` along `reference`.
  MppiCommand computeCommand(const Pose2& pose, const Twist& current, const Path& reference,
                             const Pose2& goal);
  /// Mean control sequence after the last step (before shifting), steps x (v, w).
  const Eigen::ArrayXf& meanV() const { return last_v_; }
  const Eigen::ArrayXf& meanW() const { return last_w_; }

 private:
  struct Block;
  void sampleAndScore(Block& block, bool first_block, bool first, bool cold, const Pose2& pose,
                      const Twist& current, const CostContext& context);

  const TrajectoryCost* cost_;
  MppiParams params_;
  DiffDriveModel model_;
  std::vector<std::unique_ptr<Block>> blocks_;
  Eigen::ArrayXf mean_v_, mean_w_, last_v_, last_w_;
  Eigen::ArrayXf weights_;
  bool cold_ = true;
};

const char* toString(MppiStatus status);

}  // namespace terranav
