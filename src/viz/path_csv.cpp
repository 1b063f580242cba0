#include "terranav/viz/path_csv.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"

namespace terranav::viz {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double parseNumber(const std::string& text, const std::string& file, int line,
                   const std::string& column) {
  double value = 0.0;
  TERRANAV_REQUIRE(io::parseNumber(text, value), file,
                   "line " + std::to_string(line) + ", column " + column,
                   "expected a finite number", text);
  return value;
}

}  // namespace

Path readPathCsv(const std::string& path) {
  std::istringstream in(readFile(path));
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!trim(line).empty()) {
      header = splitFields(line);
      break;
    }
  }
  TERRANAV_REQUIRE(!header.empty(), path, "header", "empty file; expected a header line x,y[,yaw]",
                   "");
  int ix = -1, iy = -1, iyaw = -1;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const std::string name = io::lowerCase(header[i]);
    if (name == "x") ix = static_cast<int>(i);
    if (name == "y") iy = static_cast<int>(i);
    if (name == "yaw") iyaw = static_cast<int>(i);
  }
  TERRANAV_REQUIRE(ix >= 0 && iy >= 0, path, "line " + std::to_string(line_number),
                   "header must name the columns x and y (and optionally yaw)", trim(line));
  Path poses;
  while (std::getline(in, line)) {
    ++line_number;
    if (trim(line).empty()) continue;
    const auto fields = splitFields(line);
    TERRANAV_REQUIRE(fields.size() == header.size(), path, "line " + std::to_string(line_number),
                     "expected " + std::to_string(header.size()) + " comma-separated fields",
                     trim(line));
    Pose2 pose;
    pose.x = parseNumber(fields[ix], path, line_number, "x");
    pose.y = parseNumber(fields[iy], path, line_number, "y");
    if (iyaw >= 0) pose.yaw = parseNumber(fields[iyaw], path, line_number, "yaw");
    poses.push_back(pose);
  }
  return poses;
}

void writePathCsv(const Path& poses, const std::string& path) {
  std::string text = "x,y,yaw\n";
  char buffer[96];
  for (const auto& p : poses) {
    std::snprintf(buffer, sizeof(buffer), "%.6f,%.6f,%.6f\n", p.x, p.y, p.yaw);
    text += buffer;
  }
  writeFileAtomically(path, text);
}

}  // namespace terranav::viz
