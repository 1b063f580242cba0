#include "terranav/robot/robot_params.hpp"

#include <cmath>

#include "terranav/core/param_table.hpp"

namespace terranav {

namespace {

struct RobotNumber {
  const char* key;
  double RobotParams::*member;
  ParamRange range;
};

// The one list of robot keys: file reading, validation, overrides and lookups all use it.
const RobotNumber kRobotNumbers[] = {
    {"footprint_radius_m", &RobotParams::footprint_radius_m, ParamRange::kPositive},
    {"length_m", &RobotParams::length_m, ParamRange::kPositive},
    {"width_m", &RobotParams::width_m, ParamRange::kPositive},
    {"height_m", &RobotParams::height_m, ParamRange::kPositive},
    {"wheel_base_m", &RobotParams::wheel_base_m, ParamRange::kPositive},
    {"track_width_m", &RobotParams::track_width_m, ParamRange::kPositive},
    {"clearance_m", &RobotParams::clearance_m, ParamRange::kNonNegative},
    {"com_height_m", &RobotParams::com_height_m, ParamRange::kPositive},
    {"max_v_mps", &RobotParams::max_v_mps, ParamRange::kPositive},
    {"min_v_mps", &RobotParams::min_v_mps, ParamRange::kNonPositive},
    {"max_w_radps", &RobotParams::max_w_radps, ParamRange::kPositive},
    {"max_v_acc_mps2", &RobotParams::max_v_acc_mps2, ParamRange::kPositive},
    {"max_w_acc_radps2", &RobotParams::max_w_acc_radps2, ParamRange::kPositive},
    {"max_slope_rad", &RobotParams::max_slope_rad, ParamRange::kPositive},
    {"max_roughness_m", &RobotParams::max_roughness_m, ParamRange::kPositive},
};

const ParamTable<RobotParams>& robotTable() {
  static const ParamTable<RobotParams> table = [] {
    ParamTable<RobotParams> t;
    for (const RobotNumber& n : kRobotNumbers) t.number(n.key, n.member, n.range);
    return t;
  }();
  return table;
}

const RobotNumber* findNumber(const std::string& key) {
  for (const RobotNumber& n : kRobotNumbers)
    if (key == n.key) return &n;
  return nullptr;
}

std::string validKeys() {
  std::string s;
  for (const RobotNumber& n : kRobotNumbers) s += std::string(s.empty() ? "" : ", ") + n.key;
  return s;
}

}  // namespace

void RobotParams::validate(const std::string& source) const {
  robotTable().validate(*this, source);
}

DiffDriveLimits RobotParams::driveLimits() const {
  DiffDriveLimits l;
  l.v_min_mps = min_v_mps;
  l.v_max_mps = max_v_mps;
  l.w_max_radps = max_w_radps;
  l.v_acc_max = max_v_acc_mps2;
  l.w_acc_max = max_w_acc_radps2;
  return l;
}

std::string RobotParams::origin() const {
  return source_file.empty() ? "robot " + name : source_file;
}

RobotParams loadRobotParams(const std::string& path) {
  const ConfigNode node = ConfigNode::loadFile(path);
  RobotParams p;
  robotTable().readStrict(node, p, {"name"});
  node.read("name", p.name);
  p.source_file = path;
  p.validate(path);
  return p;
}

std::vector<std::string> robotParamKeys() { return robotTable().keys(); }

double robotValue(const RobotParams& robot, const std::string& key, const std::string& source) {
  const RobotNumber* n = findNumber(key);
  TERRANAV_REQUIRE(n != nullptr, source, key, "is not a robot key (valid: " + validKeys() + ")",
                   key);
  return robot.*(n->member);
}

RobotValues readRobotValues(const ConfigNode& node) {
  node.allowOnly(robotParamKeys());
  RobotValues values;
  for (const RobotNumber& n : kRobotNumbers)
    if (node.has(n.key)) values.emplace_back(n.key, node.child(n.key).as<double>());
  return values;
}

RobotParams applyRobotOverrides(const RobotParams& robot, const RobotValues& overrides,
                                const std::string& source, std::vector<RobotOverride>* applied) {
  RobotParams out = robot;
  for (const auto& [key, value] : overrides) {
    const RobotNumber* n = findNumber(key);
    TERRANAV_REQUIRE(n != nullptr, source, "robot_overrides." + key, "is not a robot key", key);
    if (applied) applied->push_back({key, robot.*(n->member), value, source});
    out.*(n->member) = value;
  }
  out.validate(source + ": robot_overrides");
  return out;
}

void requireRobotValues(const RobotParams& robot, const RobotValues& expected,
                        const std::string& source) {
  for (const auto& [key, value] : expected) {
    const double actual = robotValue(robot, key, source);
    TERRANAV_REQUIRE(actual == value, source, "robot." + key,
                     "expects " + toText(value) + " but " + robot.origin() + " has " +
                         toText(actual) + " (add robot_overrides: {" + key +
                         ": ...} to the preset to replace the robot's value on purpose)",
                     toText(value));
  }
}

std::string describeOverrides(const std::vector<RobotOverride>& overrides) {
  if (overrides.empty()) return "none";
  std::string s;
  for (const RobotOverride& o : overrides)
    s += std::string(s.empty() ? "" : "; ") + o.key + " " + toText(o.robot_value) + " -> " +
         toText(o.value) + " (" + o.source + ")";
  return s;
}

}  // namespace terranav
