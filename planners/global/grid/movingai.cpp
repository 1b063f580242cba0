#include "terranav/planners/global/grid/movingai.hpp"

#include <fstream>
#include <sstream>

#include "terranav/core/error.hpp"

namespace terranav {
namespace {

std::string lineKey(int line) { return "line " + toText(line); }

// Reads "<key> <int>" from the next line.
int readHeaderInt(std::istream& in, const std::string& path, int& line, const char* key) {
  std::string text;
  TERRANAV_REQUIRE(static_cast<bool>(std::getline(in, text)), path, lineKey(line + 1),
                   std::string("missing header line '") + key + " N'", "end of file");
  ++line;
  std::istringstream ls(text);
  std::string word;
  int value = 0;
  ls >> word >> value;
  TERRANAV_REQUIRE(word == key && !ls.fail() && value > 0, path, lineKey(line),
                   std::string("expected '") + key + " N' with N > 0", text);
  return value;
}

}  // namespace

MovingAiMap loadMovingAiMap(const std::string& path) {
  std::ifstream in(path);
  TERRANAV_REQUIRE(in.good(), path, "file", "cannot open the MovingAI map", path);
  int line = 0;
  std::string text;
  TERRANAV_REQUIRE(static_cast<bool>(std::getline(in, text)), path, lineKey(1),
                   "expected 'type octile'", "end of file");
  ++line;
  TERRANAV_REQUIRE(text.rfind("type ", 0) == 0, path, lineKey(1), "expected 'type octile'", text);
  const int height = readHeaderInt(in, path, line, "height");
  const int width = readHeaderInt(in, path, line, "width");
  TERRANAV_REQUIRE(std::getline(in, text) && text.rfind("map", 0) == 0, path, lineKey(line + 1),
                   "expected 'map'", text);
  ++line;
  MovingAiMap map;
  map.geometry.origin = Eigen::Vector2d::Zero();
  map.geometry.resolution = 1.0;
  map.geometry.size_x = width;
  map.geometry.size_y = height;
  map.passable = MaskLayer::Zero(width, height);
  for (int y = 0; y < height; ++y) {
    TERRANAV_REQUIRE(static_cast<bool>(std::getline(in, text)), path, lineKey(line + 1),
                     "fewer map rows than the header's height " + toText(height), "end of file");
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    TERRANAV_REQUIRE(static_cast<int>(text.size()) == width, path, lineKey(line),
                     "row length differs from the header's width " + toText(width), text);
    for (int x = 0; x < width; ++x) {
      const char c = text[x];
      const bool passable = c == '.' || c == 'G' || c == 'S';
      const bool blocked = c == '@' || c == 'O' || c == 'T' || c == 'W';
      TERRANAV_REQUIRE(passable || blocked, path, lineKey(line) + " column " + toText(x + 1),
                       "unknown terrain character (expected one of . G S @ O T W)",
                       std::string(1, c));
      map.passable(x, height - 1 - y) = passable ? 1 : 0;
    }
  }
  return map;
}

std::vector<MovingAiProblem> loadMovingAiScenario(const std::string& path) {
  std::ifstream in(path);
  TERRANAV_REQUIRE(in.good(), path, "file", "cannot open the MovingAI scenario", path);
  std::string text;
  int line = 0;
  std::vector<MovingAiProblem> problems;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty()) continue;
    if (line == 1 && text.rfind("version", 0) == 0) continue;
    std::istringstream ls(text);
    MovingAiProblem p;
    int width = 0, height = 0;
    ls >> p.bucket >> p.map >> width >> height >> p.start_x >> p.start_y >> p.goal_x >> p.goal_y >>
        p.optimal_length;
    TERRANAV_REQUIRE(
        !ls.fail() && width > 0 && height > 0 && p.optimal_length >= 0.0, path, lineKey(line),
        "expected 'bucket map width height start_x start_y goal_x goal_y length'", text);
    TERRANAV_REQUIRE(p.start_x >= 0 && p.start_x < width && p.goal_x >= 0 && p.goal_x < width &&
                         p.start_y >= 0 && p.start_y < height && p.goal_y >= 0 && p.goal_y < height,
                     path, lineKey(line), "start or goal outside the stated map size", text);
    problems.push_back(p);
  }
  return problems;
}

Eigen::Vector2d movingAiCellCenter(const MovingAiMap& map, int x, int y) {
  return map.geometry.cellCenter({x, map.geometry.size_y - 1 - y});
}

ElevationMap movingAiElevation(const MovingAiMap& map, double obstacle_height_m) {
  Eigen::MatrixXf z =
      (1 - map.passable.cast<float>().array()).matrix() * static_cast<float>(obstacle_height_m);
  return ElevationMap(map.geometry, std::move(z));
}

}  // namespace terranav
