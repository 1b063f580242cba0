#pragma once
// Errors for bad configuration and input: found at load time, one message naming the source
// (file), the key or line, the bad value and what was expected.

#include <sstream>
#include <stdexcept>
#include <string>

namespace terranav {

/// Bad input or configuration; the CLI prints what() on one line and exits with code 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds "<source>: <key>: <message> (got <value>)" in one place so every error reads alike.
std::string formatInputError(const std::string& source, const std::string& key,
                             const std::string& message, const std::string& value = {});

/// Throws InputError with formatInputError's message.
[[noreturn]] void throwInputError(const std::string& source, const std::string& key,
                                  const std::string& message, const std::string& value = {});

/// Converts a value to text for an error message.
template <typename T>
std::string toText(const T& value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace terranav

/// Throws terranav::InputError(source, key, message, value) unless cond holds.
#define TERRANAV_REQUIRE(cond, source, key, message, value)                        \
  do {                                                                             \
    if (!(cond)) ::terranav::throwInputError((source), (key), (message), (value)); \
  } while (false)
