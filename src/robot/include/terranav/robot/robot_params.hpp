#pragma once
// Physical robot parameters: footprint, chassis box, limits. Presets by name in
// scenarios/robots/*.yaml are read by loadRobotParams.

#include <string>

namespace terranav {

/// A four-wheel differential-drive robot. Defaults: the paper's MPPI experiments (footprint
/// radius 0.3 m, |v| <= 0.5 m/s, |w| <= 1.3 rad/s); chassis of the paper's simulated robot.
struct RobotParams {
  std::string name = "default";
  double footprint_radius_m = 0.3;  ///< disk used for terrain evaluation (plane fit, clearance)
  double length_m = 0.20;           ///< chassis box along x
  double width_m = 0.22;            ///< chassis box along y
  double height_m = 0.10;           ///< chassis box height
  double wheel_base_m = 0.11;       ///< distance between front and rear axles
  double track_width_m = 0.20;      ///< distance between left and right wheels
  double clearance_m = 0.02;        ///< ground clearance of the chassis underside
  double com_height_m = 0.06;       ///< centre of mass above the support plane
  double max_v_mps = 0.5;
  double max_w_radps = 1.3;
  double max_slope_rad = 0.2;     ///< critical slope (authors' slope_crit)
  double max_roughness_m = 0.01;  ///< critical roughness (authors' roughness_crit)

  /// Throws InputError (naming source and key) for non-positive or non-finite values.
  void validate(const std::string& source = "robot") const;
};

/// Reads a robot YAML file (keys = RobotParams fields); unknown keys are errors.
RobotParams loadRobotParams(const std::string& path);

}  // namespace terranav
