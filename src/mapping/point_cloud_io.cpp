#include "terranav/mapping/point_cloud_io.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <vector>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"

namespace terranav {
namespace {

std::string lineKey(long line) { return "line " + std::to_string(line); }

// Values per data row: far above any real PCD layout, small enough to sum without overflow.
constexpr long long kMaxColumns = 1'000'000;

// Appends one point, enforcing the size limit.
void addPoint(std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& p,
              const std::string& path, long max_points) {
  TERRANAV_REQUIRE(static_cast<long>(points.size()) < max_points, path, "points",
                   "more points than the limit (max_points)", toText(max_points));
  points.push_back(p);
}

PointCloud finish(std::vector<Eigen::Vector3f>& points, const std::string& path) {
  TERRANAV_REQUIRE(!points.empty(), path, "points", "the file holds no points", "0");
  PointCloud cloud;
  cloud.points.resize(3, static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i)
    cloud.points.col(static_cast<Eigen::Index>(i)) = points[i];
  return cloud;
}

PointCloud loadXyz(std::istream& in, const std::string& path, long max_points) {
  std::vector<Eigen::Vector3f> points;
  std::string line;
  for (long n = 1; std::getline(in, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::replace(line.begin(), line.end(), ',', ' ');
    const auto tokens = io::splitWhitespace(line);
    if (tokens.empty()) continue;
    Eigen::Vector3f p;
    bool ok = tokens.size() == 3;
    for (int k = 0; ok && k < 3; ++k)
      ok = io::parseNumber(tokens[static_cast<std::size_t>(k)], p[k], true);
    TERRANAV_REQUIRE(ok, path, lineKey(n), "expected three numbers x y z", line);
    addPoint(points, p, path, max_points);
  }
  return finish(points, path);
}

// Values per data row; column[k] receives the column of x, y, z. Summed in long long and
// bounded: COUNT entries near INT_MAX would overflow an int total.
int dataColumns(const std::vector<std::string>& fields, const std::vector<int>& counts,
                const std::string& path, int column[3]) {
  long long total = 0;
  for (std::size_t f = 0; f < fields.size(); ++f) {
    for (int k = 0; k < 3; ++k)
      if (fields[f] == std::string(1, static_cast<char>('x' + k)))
        column[k] = static_cast<int>(total);
    total += counts[f];
    checkedIntFrom(total, path, "COUNT (values per row)", 1, kMaxColumns);
  }
  TERRANAV_REQUIRE(column[0] >= 0 && column[1] >= 0 && column[2] >= 0, path, "FIELDS",
                   "must include x, y and z", io::joined(fields));
  return static_cast<int>(total);
}

PointCloud loadPcd(std::istream& in, const std::string& path, long max_points) {
  std::vector<std::string> fields;
  std::vector<int> counts;
  long declared = -1;
  Eigen::Vector3d viewpoint = Eigen::Vector3d::Zero();
  std::string line;
  long n = 0;
  bool data = false;
  while (!data && std::getline(in, line)) {
    ++n;
    const auto tokens = io::splitWhitespace(line);
    if (tokens.empty() || tokens[0][0] == '#') continue;
    const std::string key(tokens[0]);
    if (key == "FIELDS") {
      for (std::size_t k = 1; k < tokens.size(); ++k) fields.emplace_back(tokens[k]);
    } else if (key == "COUNT") {
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        int c = 0;
        TERRANAV_REQUIRE(io::parseNumber(tokens[k], c) && c >= 1, path, lineKey(n),
                         "COUNT entries must be positive integers", line);
        counts.push_back(c);
      }
    } else if (key == "POINTS") {
      TERRANAV_REQUIRE(tokens.size() == 2 && io::parseNumber(tokens[1], declared) && declared >= 0,
                       path, lineKey(n), "POINTS must be one non-negative integer", line);
    } else if (key == "VIEWPOINT") {
      bool ok = tokens.size() == 8;
      for (int k = 0; ok && k < 3; ++k)
        ok = io::parseNumber(tokens[static_cast<std::size_t>(k + 1)], viewpoint[k]);
      TERRANAV_REQUIRE(ok, path, lineKey(n), "VIEWPOINT must be tx ty tz qw qx qy qz", line);
    } else if (key == "DATA") {
      TERRANAV_REQUIRE(tokens.size() == 2 && tokens[1] == "ascii", path, lineKey(n),
                       "only DATA ascii is read (convert binary files with "
                       "pcl_convert_pcd_ascii_binary)",
                       line);
      data = true;
    } else {
      TERRANAV_REQUIRE(
          key == "VERSION" || key == "SIZE" || key == "TYPE" || key == "WIDTH" || key == "HEIGHT",
          path, lineKey(n), "unknown PCD header entry", line);
    }
  }
  TERRANAV_REQUIRE(data, path, "DATA", "the header ends without a DATA line", "");
  if (counts.empty()) counts.assign(fields.size(), 1);
  TERRANAV_REQUIRE(counts.size() == fields.size(), path, "COUNT",
                   "needs one entry per field of FIELDS", toText(counts.size()));
  TERRANAV_REQUIRE(declared >= 0, path, "POINTS", "the header does not say how many points", "");
  int column[3] = {-1, -1, -1};
  const int columns = dataColumns(fields, counts, path, column);
  std::vector<Eigen::Vector3f> points;
  SizeBudget::require(static_cast<double>(declared), max_points, "points", path, "POINTS");
  points.reserve(static_cast<std::size_t>(declared));
  while (std::getline(in, line)) {
    ++n;
    const auto tokens = io::splitWhitespace(line);
    if (tokens.empty()) continue;
    TERRANAV_REQUIRE(static_cast<int>(tokens.size()) == columns, path, lineKey(n),
                     "expected " + std::to_string(columns) + " values (FIELDS and COUNT)", line);
    Eigen::Vector3f p;
    bool ok = true;
    for (int k = 0; ok && k < 3; ++k)
      ok = io::parseNumber(tokens[static_cast<std::size_t>(column[k])], p[k], true);
    TERRANAV_REQUIRE(ok, path, lineKey(n), "x, y and z must be numbers or nan", line);
    addPoint(points, p, path, max_points);
  }
  TERRANAV_REQUIRE(static_cast<long>(points.size()) == declared, path, "POINTS",
                   "the header says " + std::to_string(declared) + " points but the data has " +
                       std::to_string(points.size()),
                   toText(declared));
  PointCloud cloud = finish(points, path);
  cloud.origin = viewpoint;
  return cloud;
}

}  // namespace

bool pointCloudFormatHasOrigin(const std::string& path) {
  return io::fileExtension(path) == ".pcd";
}

PointCloud loadPointCloud(const std::string& path, long max_points) {
  const std::string ext = io::fileExtension(path);
  TERRANAV_REQUIRE(ext == ".xyz" || ext == ".pcd", path, "extension",
                   "point clouds are read from .xyz or ASCII .pcd files", ext);
  TERRANAV_REQUIRE(max_points > 0, path, "max_points", "must be positive", toText(max_points));
  std::ifstream in(path);
  TERRANAV_REQUIRE(in.good(), path, "file", "cannot be opened", path);
  return ext == ".xyz" ? loadXyz(in, path, max_points) : loadPcd(in, path, max_points);
}

void savePointCloud(const PointCloud& cloud, const std::string& path) {
  const std::string ext = io::fileExtension(path);
  TERRANAV_REQUIRE(ext == ".xyz" || ext == ".pcd", path, "extension",
                   "point clouds are written as .xyz or ASCII .pcd files", ext);
  std::ostringstream out;
  out << std::setprecision(9);
  if (ext == ".pcd") {
    out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\n"
        << "TYPE F F F\nCOUNT 1 1 1\nWIDTH " << cloud.size() << "\nHEIGHT 1\nVIEWPOINT "
        << cloud.origin.x() << " " << cloud.origin.y() << " " << cloud.origin.z() << " 1 0 0 0\n"
        << "POINTS " << cloud.size() << "\nDATA ascii\n";
  }
  for (long i = 0; i < cloud.size(); ++i)
    out << cloud.points(0, i) << " " << cloud.points(1, i) << " " << cloud.points(2, i) << "\n";
  writeFileAtomically(path, out.str());
}

}  // namespace terranav
