// The reference paper's authors' XML maps and task files.
//
// Map geometry (grid_map convention, authors-experiments/README.md): the map is centred on the
// origin; matrix row r runs along x and column c along y, both decreasing from the +x/+y corner:
//   x = rows res / 2 - (r + 0.5) res,   y = cols res / 2 - (c + 0.5) res.
// Our cell (ix, iy) has its centre at origin + ((ix + 0.5) res, (iy + 0.5) res) with
// origin = (-rows res / 2, -cols res / 2), so ix = rows - 1 - r and iy = cols - 1 - c.

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

void parseXmlFile(XMLDocument& doc, const std::string& path) {
  const std::string text = readFile(path);
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    const char* name = doc.ErrorName();
    throwInputError(
        path, "line " + std::to_string(doc.ErrorLineNum()),
        std::string("malformed or truncated XML (") + (name ? name : "parse error") + ")");
  }
}

std::string lineKey(const XMLElement* element, const std::string& what) {
  return "line " + std::to_string(element->GetLineNum()) + ": " + what;
}

const XMLElement* requireChild(const XMLElement* parent, const char* name,
                               const std::string& path) {
  const XMLElement* child = parent->FirstChildElement(name);
  if (!child)
    throwInputError(path, lineKey(parent, "<" + std::string(parent->Name()) + ">"),
                    std::string("missing element <") + name + ">");
  return child;
}

double readPositiveNumber(const XMLElement* root, const char* name, const std::string& path) {
  const XMLElement* element = requireChild(root, name, path);
  const char* text = element->GetText();
  const auto tokens = io::splitWhitespace(text ? text : "");
  double value = 0.0;
  if (tokens.size() != 1 || !io::parseNumber(tokens[0], value) || !(value > 0.0))
    throwInputError(path, lineKey(element, "<" + std::string(name) + ">"),
                    "expected a positive number", text ? text : "");
  return value;
}

long readPositiveInt(const XMLElement* root, const char* name, const std::string& path) {
  const XMLElement* element = requireChild(root, name, path);
  const char* text = element->GetText();
  const auto tokens = io::splitWhitespace(text ? text : "");
  long value = 0;
  if (tokens.size() != 1 || !io::parseInt(tokens[0], value) || value <= 0)
    throwInputError(path, lineKey(element, "<" + std::string(name) + ">"),
                    "expected a positive whole number", text ? text : "");
  return value;
}

double readAttribute(const XMLElement* element, const char* name, const std::string& path,
                     const std::string& where) {
  const char* text = element->Attribute(name);
  if (!text)
    throwInputError(path, where + " <" + element->Name() + ">",
                    std::string("missing attribute ") + name);
  double value = 0.0;
  if (!io::parseNumber(std::string_view(text), value))
    throwInputError(path, where + " <" + element->Name() + "> " + name, "expected a finite number",
                    text);
  return value;
}

Pose2 readTaskPose(const XMLElement* task, const char* name, const std::string& path,
                   const std::string& where) {
  const XMLElement* element = task->FirstChildElement(name);
  if (!element) throwInputError(path, where, std::string("missing element <") + name + ">");
  Pose2 pose;
  pose.x = readAttribute(element, "pos_x", path, where);
  pose.y = readAttribute(element, "pos_y", path, where);
  // Yaw-only quaternions: q_x and q_y are zero in the authors' files and may be left out.
  for (const char* axis : {"q_x", "q_y"}) {
    if (!element->Attribute(axis)) continue;
    const double q = readAttribute(element, axis, path, where);
    TERRANAV_REQUIRE(std::abs(q) < 1e-6, path, where + " <" + name + "> " + axis,
                     "only yaw rotations are supported (q_x = q_y = 0)", toText(q));
  }
  const double qz = readAttribute(element, "q_z", path, where);
  const double qw = readAttribute(element, "q_w", path, where);
  TERRANAV_REQUIRE(std::hypot(qz, qw) > 1e-9, path, where + " <" + name + ">",
                   "quaternion (q_z, q_w) has zero length", toText(qz) + ", " + toText(qw));
  pose.yaw = wrapAngle(yawFromQuaternion(qz, qw));
  return pose;
}

}  // namespace

ElevationMap loadAuthorsXmlMap(const std::string& path) {
  XMLDocument doc;
  parseXmlFile(doc, path);
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "map")
    throwInputError(path, "root element", "expected <map>", root ? root->Name() : "");
  const double resolution = readPositiveNumber(root, "resolution", path);
  const long cols = readPositiveInt(root, "width", path);
  const long rows = readPositiveInt(root, "height", path);
  const XMLElement* grid = requireChild(root, "grid", path);
  GridGeometry::checkSize(static_cast<double>(rows), static_cast<double>(cols), path,
                          "<height> x <width>");

  GridGeometry geometry;
  geometry.resolution = resolution;
  geometry.size_x = static_cast<int>(rows);
  geometry.size_y = static_cast<int>(cols);
  geometry.origin = Eigen::Vector2d(-0.5 * rows * resolution, -0.5 * cols * resolution);
  geometry.validate(path);
  Eigen::MatrixXf elevation(rows, cols);

  long r = 0;
  for (const XMLElement* row = grid->FirstChildElement("row"); row;
       row = row->NextSiblingElement("row"), ++r) {
    const std::string where = lineKey(row, "row " + std::to_string(r));
    TERRANAV_REQUIRE(r < rows, path, where, "more rows than <height>", std::to_string(rows));
    const char* text = row->GetText();
    const auto tokens = io::splitWhitespace(text ? text : "");
    TERRANAV_REQUIRE(static_cast<long>(tokens.size()) == cols, path, where,
                     "row has " + std::to_string(tokens.size()) + " values but <width> is " +
                         std::to_string(cols),
                     std::to_string(tokens.size()));
    for (long c = 0; c < cols; ++c) {
      float z = 0.0f;
      // "nan" is our unknown cell; any other non-number is an error.
      if (!io::parseNumber(tokens[c], z, /*allow_nan=*/true))
        throwInputError(path, where + ", column " + std::to_string(c),
                        "expected a number (or nan for unknown)", std::string(tokens[c]));
      elevation(rows - 1 - r, cols - 1 - c) =
          std::isnan(z) ? std::numeric_limits<float>::quiet_NaN() : z;
    }
  }
  TERRANAV_REQUIRE(r == rows, path, lineKey(grid, "<grid>"),
                   "has " + std::to_string(r) + " rows but <height> is " + std::to_string(rows),
                   std::to_string(r));
  return ElevationMap(geometry, std::move(elevation), path);
}

void saveAuthorsXmlMap(const ElevationMap& map, const std::string& path) {
  TERRANAV_REQUIRE(map.sizeX() > 0 && map.sizeY() > 0, path, "map", "cannot save an empty map", "");
  const int rows = map.sizeX();
  const int cols = map.sizeY();
  std::string out = "<?xml version=\"1.0\" ?>\n<map>\n";
  out += "  <resolution>" + io::doubleText(map.resolution()) + "</resolution>\n";
  out += "  <width>" + std::to_string(cols) + "</width>\n";
  out += "  <height>" + std::to_string(rows) + "</height>\n  <grid>\n";
  for (int r = 0; r < rows; ++r) {
    out += "    <row>";
    for (int c = 0; c < cols; ++c) {
      const float z = map.at(rows - 1 - r, cols - 1 - c);
      if (c > 0) out += ' ';
      out += std::isnan(z) ? std::string("nan") : io::floatText(z);
    }
    out += "</row>\n";
  }
  out += "  </grid>\n</map>\n";
  writeFileAtomically(path, out);
}

std::vector<NavTask> loadAuthorsTasks(const std::string& path) {
  XMLDocument doc;
  parseXmlFile(doc, path);
  const XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "tasks")
    throwInputError(path, "root element", "expected <tasks>", root ? root->Name() : "");
  std::vector<NavTask> tasks;
  for (const XMLElement* task = root->FirstChildElement("task"); task;
       task = task->NextSiblingElement("task")) {
    const char* id_text = task->Attribute("id");
    std::string where = lineKey(task, "task");
    long id = static_cast<long>(tasks.size());
    if (id_text) {
      where += " id=" + std::string(id_text);
      if (!io::parseInt(id_text, id))
        throwInputError(path, where, "task id must be a whole number", id_text);
    }
    NavTask t;
    t.id = checkedIntFrom(id, path, where + " id");
    t.start = readTaskPose(task, "start", path, where);
    t.goal = readTaskPose(task, "goal", path, where);
    tasks.push_back(t);
  }
  TERRANAV_REQUIRE(!tasks.empty(), path, "<tasks>", "no <task> elements", "");
  return tasks;
}

}  // namespace terranav
