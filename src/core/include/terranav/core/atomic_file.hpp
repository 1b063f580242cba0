#pragma once
// Results are written atomically: a temporary file beside the target, then a rename, so an
// interrupted run never leaves a half-written file.

#include <string>

namespace terranav {

/// Writes `content` to `path` through a temporary file and rename; creates parent folders.
/// Throws InputError naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace terranav
