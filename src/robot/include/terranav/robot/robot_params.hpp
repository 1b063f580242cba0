#pragma once
// The robot: the one owner of its geometry and limits (DESIGN section 2). Analysis, cost and
// controller parameters take their footprint radius, velocity limits and slope/roughness limits
// from here; a controller preset changes a robot value only through a named override
// (`robot_overrides:`), which the run's provenance prints. Presets by name live in
// scenarios/robots/*.yaml and are read by loadRobotParams.

#include <string>
#include <utility>
#include <vector>

#include "terranav/robot/diff_drive.hpp"

namespace terranav {

class ConfigNode;

/// A four-wheel differential-drive robot. Defaults: the paper's MPPI experiments (footprint
/// radius 0.3 m, |v| <= 0.5 m/s, |w| <= 1.3 rad/s); chassis of the paper's simulated robot.
struct RobotParams {
  std::string name = "default";
  std::string source_file;          ///< file it was read from ("" for built-in defaults)
  double footprint_radius_m = 0.3;  ///< disk used for terrain evaluation (plane fit, clearance)
  double length_m = 0.20;           ///< chassis box along x
  double width_m = 0.22;            ///< chassis box along y
  double height_m = 0.10;           ///< chassis box height
  double wheel_base_m = 0.11;       ///< distance between front and rear axles
  double track_width_m = 0.20;      ///< distance between left and right wheels
  double clearance_m = 0.02;        ///< ground clearance of the chassis underside
  double com_height_m = 0.06;       ///< centre of mass above the support plane
  double max_v_mps = 0.5;           ///< largest forward velocity
  double min_v_mps = -0.5;          ///< most negative (backward) velocity
  double max_w_radps = 1.3;         ///< |w| limit
  double max_v_acc_mps2 = 1.0;      ///< |dv/dt| limit
  double max_w_acc_radps2 = 2.0;    ///< |dw/dt| limit
  double max_slope_rad = 0.2;       ///< critical slope (authors' slope_crit)
  double max_roughness_m = 0.01;    ///< critical roughness (authors' roughness_crit)

  /// Throws InputError (naming source and key) for non-positive or non-finite values.
  void validate(const std::string& source = "robot") const;
  /// The velocity and acceleration limits of the (v, w) commands.
  DiffDriveLimits driveLimits() const;
  /// Where the robot came from, for messages: the file, else "robot <name>".
  std::string origin() const;
};

/// Reads a robot YAML file (keys = RobotParams fields); unknown keys are errors.
RobotParams loadRobotParams(const std::string& path);

/// Every numeric robot key, in file order.
std::vector<std::string> robotParamKeys();
/// The value of a numeric robot key; throws InputError naming `source` for an unknown key.
double robotValue(const RobotParams& robot, const std::string& key, const std::string& source);

/// Robot values given by key in a mapping (a preset's `robot:` or `robot_overrides:` section);
/// keys must be robot keys, values finite numbers.
using RobotValues = std::vector<std::pair<std::string, double>>;
RobotValues readRobotValues(const ConfigNode& node);

/// One robot value replaced by a preset.
struct RobotOverride {
  std::string key;
  double robot_value = 0.0;  ///< the robot file's value
  double value = 0.0;        ///< the value used
  std::string source;        ///< the file that asked for it
};

/// The robot with `overrides` applied (validated again, naming `source`).
RobotParams applyRobotOverrides(const RobotParams& robot, const RobotValues& overrides,
                                const std::string& source, std::vector<RobotOverride>* applied);
/// Throws InputError naming both files when a value `expected` by `source` differs from the
/// robot's (the preset was tuned for another robot: use robot_overrides to say so).
void requireRobotValues(const RobotParams& robot, const RobotValues& expected,
                        const std::string& source);
/// "key 0.3 -> 0.2 (file)" joined by "; ", or "none".
std::string describeOverrides(const std::vector<RobotOverride>& overrides);

}  // namespace terranav
