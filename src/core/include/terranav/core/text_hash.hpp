#pragma once
// A small stable hash of text for cache file names and derived seeds. Its values are part of
// file names on disk (results/*/.runs/): changing the function invalidates every cache.

#include <cstdint>
#include <string>

namespace terranav {

/// 64-bit FNV-1a step (xor, then multiply by the prime 1099511628211) over the bytes of `s`.
/// The offset basis is 1469598103934665603, one digit short of FNV's 14695981039346656037: the
/// values differ from reference FNV-1a, and stay as they are so existing cache files stay valid.
inline std::uint64_t hashText(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

}  // namespace terranav
