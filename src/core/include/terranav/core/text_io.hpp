#pragma once
// Text helpers shared by the readers and writers of every layer: locale-independent number
// parsing and printing, whitespace splitting, case folding and joining lists for messages.

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace terranav::io {

/// Splits on spaces, tabs, CR and LF; empty tokens are dropped.
inline std::vector<std::string_view> splitWhitespace(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t begin = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > begin) out.push_back(text.substr(begin, i - begin));
  }
  return out;
}

/// Parses the whole token as a number (from_chars: no locale). Infinity ("inf", "-inf") is
/// accepted only when allow_infinite is set, NaN text ("nan", "NaN") only when allow_nan is.
/// A leading '+' is accepted.
template <typename T>
bool parseNumber(std::string_view token, T& value, bool allow_nan = false,
                 bool allow_infinite = false) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return false;
  if (std::isinf(value) && !allow_infinite) return false;
  if (std::isnan(value) && !allow_nan) return false;
  return true;
}

/// Parses the whole token as an integer.
inline bool parseInt(std::string_view token, long& value) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty()) return false;
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

/// Shortest text that reads back to the same float (9 significant digits suffice).
inline std::string floatText(float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Shortest text that reads back to the same double.
inline std::string doubleText(double value) {
  char buffer[40];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Lower-case copy of ASCII text.
inline std::string lowerCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

/// Extension of a file path with its dot, lower-cased (".pcd"); "" when there is none.
inline std::string fileExtension(const std::string& path) {
  return lowerCase(std::filesystem::path(path).extension().string());
}

/// The items with `separator` between them ("a, b, c"), for option help and error messages.
inline std::string joined(const std::vector<std::string>& items,
                          std::string_view separator = ", ") {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

}  // namespace terranav::io
