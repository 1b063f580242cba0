#include "terranav/core/yaml_config.hpp"

#include <algorithm>
#include <fstream>

namespace terranav {

ConfigNode::ConfigNode(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

ConfigNode ConfigNode::loadFile(const std::string& file) {
  std::ifstream in(file);
  if (!in) throwInputError(file, "", "cannot open file");
  try {
    return ConfigNode(YAML::LoadFile(file), file);
  } catch (const YAML::Exception& e) {
    throwInputError(file, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& source) {
  try {
    return ConfigNode(YAML::Load(text), source);
  } catch (const YAML::Exception& e) {
    throwInputError(source, "line " + std::to_string(e.mark.line + 1),
                    "YAML syntax error: " + e.msg);
  }
}

std::string ConfigNode::keyPath(const std::string& key) const {
  if (path_.empty()) return key;
  if (!key.empty() && key.front() == '[') return path_ + key;
  return path_ + "." + key;
}

void ConfigNode::allowOnly(std::initializer_list<const char*> valid) const {
  allowOnly(std::vector<std::string>(valid.begin(), valid.end()));
}

void ConfigNode::allowOnly(const std::vector<std::string>& valid) const {
  if (!node_.IsMap()) fail("expected a mapping of keys");
  for (const auto& item : node_) {
    const std::string key = item.first.as<std::string>();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    std::string list;
    for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
    throwInputError(source_, keyPath(key), "unknown key; valid keys are: " + list, key);
  }
}

ConfigNode ConfigNode::child(const std::string& key) const {
  if (!node_.IsMap()) fail("expected a mapping of keys");
  if (!node_[key]) throwInputError(source_, keyPath(key), "required key is missing");
  return ConfigNode(node_[key], source_, keyPath(key));
}

std::vector<ConfigNode> ConfigNode::sequence(const std::string& key) const {
  return child(key).elements();
}

std::vector<ConfigNode> ConfigNode::elements() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<ConfigNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], source_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

void ConfigNode::fail(const std::string& message) const {
  throwInputError(source_, path_, message, text());
}

void ConfigNode::check(bool cond, const std::string& key, const std::string& message) const {
  if (cond) return;
  const std::string value = has(key) ? ConfigNode(node_[key], source_).text() : std::string();
  throwInputError(source_, keyPath(key), message, value);
}

std::string ConfigNode::text() const {
  if (node_.IsScalar()) return node_.Scalar();
  if (node_.IsNull() || !node_.IsDefined()) return "";
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

template <>
std::string ConfigNode::as<std::string>() const {
  if (!node_.IsScalar()) fail("expected text");
  return node_.Scalar();
}

}  // namespace terranav
