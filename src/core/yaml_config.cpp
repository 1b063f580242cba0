#include "terranav/core/yaml_config.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace terranav {

ConfigNode::ConfigNode(YAML::Node node, std::string source, std::string path)
    : node_(std::move(node)), source_(std::move(source)), path_(std::move(path)) {}

namespace {

// yaml-cpp accepts a key given twice (the first wins) and keys that are lists or mappings;
// both are errors here, found once for the whole document.
void checkKeys(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      checkKeys(node[i], source, path + "[" + std::to_string(i) + "]");
    return;
  }
  if (!node.IsMap()) return;
  std::vector<std::string> seen;
  for (const auto& item : node) {
    if (!item.first.IsScalar())
      throwInputError(source, path.empty() ? "key" : path,
                      "keys must be plain names, not lists or mappings",
                      "line " + std::to_string(item.first.Mark().line + 1));
    const std::string key = item.first.Scalar();
    const std::string key_path = path.empty() ? key : path + "." + key;
    if (std::find(seen.begin(), seen.end(), key) != seen.end())
      throwInputError(source, key_path, "key given twice in one mapping", key);
    seen.push_back(key);
    checkKeys(item.second, source, key_path);
  }
}

ConfigNode checked(YAML::Node root, const std::string& source) {
  checkKeys(root, source, "");
  return ConfigNode(std::move(root), source);
}

}  // namespace

ConfigNode ConfigNode::loadFile(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throwInputError(file, "", "is a folder; expected a YAML file");
  std::ifstream in(file);
  if (!in) throwInputError(file, "", "cannot open file");
  try {
    return checked(YAML::LoadFile(file), file);
  } catch (const YAML::Exception& e) {
    throwInputError(file, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  } catch (const std::ios_base::failure& e) {
    throwInputError(file, "", std::string("cannot read the file: ") + e.what());
  }
}

ConfigNode ConfigNode::parse(const std::string& text, const std::string& source) {
  try {
    return checked(YAML::Load(text), source);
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
