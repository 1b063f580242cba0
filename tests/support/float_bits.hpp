#pragma once
// A float's bit pattern, for tests that compare results to the bit (NaN payloads and -0 too).

#include <cstdint>
#include <cstring>

namespace terranav {

inline std::uint32_t floatBits(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}

}  // namespace terranav
