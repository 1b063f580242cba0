#pragma once
// `terranav bench physics`: the paper's observations about its robot as experiments on the
// Bullet robot, and sweeps of ramp angle that find Bullet's critical angles beside the analytic
// limits.
//
// Claims (paper, "Experiments in Simulation"), each printed as "reproduced" or "not reproduced":
// the robot climbs the 0.12 rad ramp onto the 0.4 m platform; it tips over (or slides) on the
// 0.59 rad ramp, driven down and driven up (within the robot's acceleration limits, and with a
// step command); every brick (8 to 27 cm high) stops it; it passes the 1.5 cm ledge and the
// 2.5 cm pit. All on scenarios/sim_world.yaml, driven by the pure-pursuit tracker through
// checkTrajectory (or BulletWorld directly for the step commands).
//
// Sweeps: a plane of slope s, the robot facing uphill, downhill or across (left side uphill),
// standing with its brakes on for 2 s, or driving 1.2 m along the slope direction at 0.25 and
// 0.5 m/s and braking. The critical angle is the smallest slope with a physical failure
// (tipped, slid, stuck, left the map): a coarse scan in 0.1 rad steps, then bisection to
// 0.002 rad. Beside it: the static geometric limit at the robot's centre of mass, which the
// Bullet model keeps (atan(d / h)), the same with the run's acceleration (force angle,
// stability.hpp), and the friction limit atan(mu) (mu = the product of the wheels' and the ground's
// friction, as Bullet combines them), also for a slippery robot (friction 0.5 on 0.5) where sliding
// comes first. And the highest step the robot climbs (bisection), against its 2 cm clearance.
//
// Writes <output>/physics.md (claims and tables), sweeps.csv (every run), sweeps.png (the sweeps
// plotted) and README.md (command, revision, machine, how to reproduce).

#include <iosfwd>
#include <string>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What to run and where to write it.
struct PhysicsBenchOptions {
  std::string source_dir;  ///< repository root holding scenarios/
  std::string output_dir = "results/physics";
  int threads = 0;     ///< worker threads; 0 = hardware concurrency
  bool quick = false;  ///< coarser bisection (0.02 rad) and fewer cases, for tests
  RunInfo run_info;

  void validate() const;
};

/// What the run found.
struct PhysicsBenchSummary {
  int claims = 0;
  int reproduced = 0;
  int runs = 0;  ///< Bullet runs made
  double wall_s = 0.0;
  std::string markdown;  ///< physics.md
};

/// Runs every experiment and writes the files; progress lines and the claim lines go to
/// `progress`. Throws InputError for a missing scenario or an unusable output folder.
PhysicsBenchSummary runPhysicsBench(const PhysicsBenchOptions& options, std::ostream& progress);

}  // namespace terranav
