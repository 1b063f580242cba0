#include "terranav/core/error.hpp"

namespace terranav {

std::string formatInputError(const std::string& source, const std::string& key,
                             const std::string& message, const std::string& value) {
  std::string text = source.empty() ? std::string("input") : source;
  if (!key.empty()) text += ": " + key;
  text += ": " + message;
  if (!value.empty()) text += " (got '" + value + "')";
  return text;
}

void throwInputError(const std::string& source, const std::string& key, const std::string& message,
                     const std::string& value) {
  throw InputError(formatInputError(source, key, message, value));
}

}  // namespace terranav
