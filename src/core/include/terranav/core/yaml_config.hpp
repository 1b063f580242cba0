#pragma once
// Strict YAML reading for option structs. Include only from .cpp files (DESIGN: yaml-cpp stays in
// config code). Every error names the file, the dotted key path, the bad value and what was
// expected; unknown keys are errors that list the valid ones.

#include <cmath>
#include <initializer_list>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "terranav/core/error.hpp"

namespace terranav {

/// One YAML mapping (or scalar/sequence) with the file it came from and its key path.
class ConfigNode {
 public:
  ConfigNode(YAML::Node node, std::string source, std::string path = {});

  /// Parses a YAML file; a missing file or a syntax error throws InputError naming the file.
  static ConfigNode loadFile(const std::string& file);
  /// Parses YAML text; `source` names it in errors.
  static ConfigNode parse(const std::string& text, const std::string& source);

  const std::string& source() const { return source_; }
  const std::string& path() const { return path_; }
  const YAML::Node& yaml() const { return node_; }
  /// Dotted path of a child key, e.g. "terrain.primitives[2].height".
  std::string keyPath(const std::string& key) const;

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  /// Throws unless this node is a mapping whose keys are all in `valid` (lists them if not).
  void allowOnly(std::initializer_list<const char*> valid) const;
  void allowOnly(const std::vector<std::string>& valid) const;

  /// Child mapping or value; throws if absent.
  ConfigNode child(const std::string& key) const;
  /// Elements of a sequence child; throws if absent or not a sequence.
  std::vector<ConfigNode> sequence(const std::string& key) const;
  /// Elements of this node when it is a sequence.
  std::vector<ConfigNode> elements() const;

  /// Reads `key` into `value` if present (value keeps its default otherwise).
  template <typename T>
  bool read(const std::string& key, T& value) const {
    if (!has(key)) return false;
    value = child(key).as<T>();
    return true;
  }
  /// Reads a required key.
  template <typename T>
  T require(const std::string& key) const {
    return child(key).as<T>();
  }
  /// This node's scalar converted to T; non-numeric text or NaN for a number is an error.
  template <typename T>
  T as() const;

  /// Throws InputError for this node's key with the message and the node's text as the value.
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws InputError for a child key unless cond holds.
  void check(bool cond, const std::string& key, const std::string& message) const;

 private:
  std::string text() const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
};

template <typename T>
T ConfigNode::as() const {
  if (!node_.IsScalar()) fail("expected a single value");
  T value{};
  try {
    value = node_.as<T>();
  } catch (const YAML::Exception&) {
    if constexpr (std::is_same_v<T, bool>)
      fail("expected true or false");
    else if constexpr (std::is_integral_v<T>)
      fail("expected an integer");
    else if constexpr (std::is_floating_point_v<T>)
      fail("expected a number");
    else
      fail("could not read the value");
  }
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail("expected a finite number");
  }
  return value;
}

template <>
std::string ConfigNode::as<std::string>() const;

}  // namespace terranav
