#pragma once
// What `bench physics` found and how it is written: physics.md, sweeps.csv, sweeps.png and
// README.md in the output folder. Private to the layer.

#include <string>
#include <vector>

#include "physics_runs.hpp"
#include "terranav/experiments/physics_bench.hpp"

namespace terranav::physics {

/// Every result of one run of the bench.
struct PhysicsResults {
  RobotParams robot;
  std::vector<ClaimResult> claims;
  std::vector<SweepSpec> specs;
  std::vector<CriticalAngle> sweeps;    ///< per spec
  CriticalAngle step;                   ///< step height (m in the angle fields)
  CriticalAngle step_slippery_chassis;  ///< the same with kSlipperyChassisFriction
  double wall_s = 0.0;

  /// Bullet runs behind the sweeps and the step search.
  int runCount() const;
};

/// "0.25 m/s".
std::string fmtSpeed(double v);

/// Writes the four files; returns physics.md's text.
std::string writePhysicsReport(const PhysicsResults& results, const PhysicsBenchOptions& options);

}  // namespace terranav::physics
