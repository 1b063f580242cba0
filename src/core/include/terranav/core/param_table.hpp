#pragma once
// One description of an option struct drives its YAML reading, its validation and its writing
// back to YAML, so each key is spelled once. Include only from .cpp files (it includes the
// yaml-cpp based ConfigNode).

#include <functional>
#include <ostream>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "terranav/core/error.hpp"
#include "terranav/core/param_range.hpp"
#include "terranav/core/yaml_config.hpp"

namespace terranav {

/// Keys of a struct T with their members, ranges and names for enums.
template <typename T>
class ParamTable {
 public:
  /// A floating-point member.
  ParamTable& number(const char* key, double T::*member, ParamRange range) {
    entries_.push_back(
        {key, [member](const ConfigNode& n, T& v) { v.*member = n.as<double>(); },
         [member](const T& v) { return text(v.*member); },
         [member, key, range](const T& v, const std::string& source, const std::string& prefix) {
           const char* expected = "";
           TERRANAV_REQUIRE(inParamRange(v.*member, range, &expected), source, prefix + key,
                            expected, toText(v.*member));
         }});
    return *this;
  }
  /// An integer member (int or a wider unsigned type), at least `min`.
  template <typename I>
  ParamTable& integer(const char* key, I T::*member, long long min) {
    entries_.push_back(
        {key, [member](const ConfigNode& n, T& v) { v.*member = n.as<I>(); },
         [member](const T& v) { return text(v.*member); },
         [member, key, min](const T& v, const std::string& source, const std::string& prefix) {
           const bool ok = std::is_unsigned_v<I> ? (min <= 0 || v.*member >= static_cast<I>(min))
                                                 : static_cast<long long>(v.*member) >= min;
           TERRANAV_REQUIRE(ok, source, prefix + key, "must be at least " + std::to_string(min),
                            toText(v.*member));
         }});
    return *this;
  }
  /// A boolean member.
  ParamTable& flag(const char* key, bool T::*member) {
    entries_.push_back({key, [member](const ConfigNode& n, T& v) { v.*member = n.as<bool>(); },
                        [member](const T& v) { return std::string(v.*member ? "true" : "false"); },
                        nullptr});
    return *this;
  }
  /// An enum member written and read by name.
  template <typename E>
  ParamTable& choice(const char* key, E T::*member, std::vector<std::pair<const char*, E>> names) {
    entries_.push_back({key,
                        [member, names](const ConfigNode& n, T& v) {
                          const std::string s = n.as<std::string>();
                          std::string valid;
                          for (const auto& [name, value] : names) {
                            if (s == name) {
                              v.*member = value;
                              return;
                            }
                            valid += std::string(valid.empty() ? "" : ", ") + name;
                          }
                          n.fail("expected one of: " + valid);
                        },
                        [member, names](const T& v) {
                          for (const auto& [name, value] : names)
                            if (v.*member == value) return std::string(name);
                          return std::string("?");
                        },
                        nullptr});
    return *this;
  }
  /// A check across members, run by validate() after the per-key ones.
  ParamTable& check(std::function<void(const T&, const std::string&)> rule) {
    rules_.push_back(std::move(rule));
    return *this;
  }

  /// Every key, in description order.
  std::vector<std::string> keys() const {
    std::vector<std::string> k;
    for (const Entry& e : entries_) k.push_back(e.key);
    return k;
  }
  /// Reads the keys present in `node` into `value` (others keep their value). Does not check
  /// for unknown keys: see readStrict.
  void read(const ConfigNode& node, T& value) const {
    for (const Entry& e : entries_)
      if (node.has(e.key)) e.read(node.child(e.key), value);
  }
  /// read() after refusing any key that is neither described nor in `extra_keys`.
  void readStrict(const ConfigNode& node, T& value,
                  const std::vector<std::string>& extra_keys = {}) const {
    std::vector<std::string> valid = keys();
    valid.insert(valid.end(), extra_keys.begin(), extra_keys.end());
    node.allowOnly(valid);
    read(node, value);
  }
  /// Throws InputError naming `source` and the key of the first value out of range; keys are
  /// named `prefix` + key (e.g. "goal." for a nested mapping).
  void validate(const T& value, const std::string& source, const std::string& prefix = "") const {
    for (const Entry& e : entries_)
      if (e.validate) e.validate(value, source, prefix);
    for (const auto& rule : rules_) rule(value, source);
  }
  /// "key: value" lines, each prefixed by `indent`.
  void write(const T& value, std::ostream& out, const std::string& indent) const {
    for (const Entry& e : entries_) out << indent << e.key << ": " << e.write(value) << '\n';
  }
  /// "key: value" pairs joined by ", " (the body of a YAML flow mapping).
  std::string inlineText(const T& value) const {
    std::string s;
    for (const Entry& e : entries_)
      s += std::string(s.empty() ? "" : ", ") + e.key + ": " + e.write(value);
    return s;
  }
  /// The text of one key's value, or "" for an unknown key.
  std::string valueText(const T& value, const std::string& key) const {
    for (const Entry& e : entries_)
      if (key == e.key) return e.write(value);
    return "";
  }

 private:
  struct Entry {
    const char* key;
    std::function<void(const ConfigNode&, T&)> read;
    std::function<std::string(const T&)> write;
    std::function<void(const T&, const std::string&, const std::string&)> validate;
  };
  template <typename V>
  static std::string text(V v) {
    std::ostringstream o;
    o << v;
    return o.str();
  }

  std::vector<Entry> entries_;
  std::vector<std::function<void(const T&, const std::string&)>> rules_;
};

}  // namespace terranav
