#pragma once
// Paths as CSV: a header line naming the columns, then one pose per line. The columns x and y
// (metres, map frame) are required, yaw (rad) is optional; other columns are ignored, so files
// with extra fields (time, velocities, ...) load as well.

#include <string>

#include "terranav/core/pose.hpp"

namespace terranav::viz {

/// Reads a path CSV; throws InputError naming the file, the line and the bad value.
Path readPathCsv(const std::string& path);

/// Writes "x,y,yaw" with a header line, atomically.
void writePathCsv(const Path& poses, const std::string& path);

}  // namespace terranav::viz
