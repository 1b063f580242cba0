#pragma once
// Point cloud files, chosen by extension:
//   .xyz  one point per line, "x y z" separated by spaces, tabs or commas; '#' starts a comment.
//         It carries no sensor position.
//   .pcd  PCL's point cloud data, ASCII encoding: FIELDS must include x, y and z (other fields
//         are skipped, COUNT respected), POINTS gives the number of points, VIEWPOINT the
//         sensor position. "nan" coordinates (invalid returns of organised clouds) are kept.
// Points are in the map frame.

#include <string>

#include "terranav/mapping/point_cloud.hpp"

namespace terranav {

/// Reads a .xyz or ASCII .pcd file (origin: the PCD VIEWPOINT, zero for .xyz). Throws
/// InputError naming the file, the line and the bad text; a file without points or with more
/// than max_points is an error.
PointCloud loadPointCloud(const std::string& path, long max_points = 50'000'000);

/// Whether the format of `path` stores the sensor position (.pcd does, .xyz does not).
bool pointCloudFormatHasOrigin(const std::string& path);

/// Writes .xyz or ASCII .pcd (fields x y z, VIEWPOINT at the cloud's origin) atomically.
void savePointCloud(const PointCloud& cloud, const std::string& path);

}  // namespace terranav
