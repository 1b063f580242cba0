#include "terranav/robot/robot_params.hpp"

#include <cmath>

#include "terranav/core/yaml_config.hpp"

namespace terranav {

void RobotParams::validate(const std::string& source) const {
  const std::pair<const char*, double> positive[] = {{"footprint_radius_m", footprint_radius_m},
                                                     {"length_m", length_m},
                                                     {"width_m", width_m},
                                                     {"height_m", height_m},
                                                     {"wheel_base_m", wheel_base_m},
                                                     {"track_width_m", track_width_m},
                                                     {"com_height_m", com_height_m},
                                                     {"max_v_mps", max_v_mps},
                                                     {"max_w_radps", max_w_radps},
                                                     {"max_slope_rad", max_slope_rad},
                                                     {"max_roughness_m", max_roughness_m}};
  for (const auto& [key, value] : positive)
    TERRANAV_REQUIRE(std::isfinite(value) && value > 0.0, source, key, "must be positive",
                     toText(value));
  TERRANAV_REQUIRE(std::isfinite(clearance_m) && clearance_m >= 0.0, source, "clearance_m",
                   "must be zero or positive", toText(clearance_m));
}

RobotParams loadRobotParams(const std::string& path) {
  const ConfigNode node = ConfigNode::loadFile(path);
  node.allowOnly({"name", "footprint_radius_m", "length_m", "width_m", "height_m", "wheel_base_m",
                  "track_width_m", "clearance_m", "com_height_m", "max_v_mps", "max_w_radps",
                  "max_slope_rad", "max_roughness_m"});
  RobotParams p;
  node.read("name", p.name);
  node.read("footprint_radius_m", p.footprint_radius_m);
  node.read("length_m", p.length_m);
  node.read("width_m", p.width_m);
  node.read("height_m", p.height_m);
  node.read("wheel_base_m", p.wheel_base_m);
  node.read("track_width_m", p.track_width_m);
  node.read("clearance_m", p.clearance_m);
  node.read("com_height_m", p.com_height_m);
  node.read("max_v_mps", p.max_v_mps);
  node.read("max_w_radps", p.max_w_radps);
  node.read("max_slope_rad", p.max_slope_rad);
  node.read("max_roughness_m", p.max_roughness_m);
  p.validate(path);
  return p;
}

}  // namespace terranav
