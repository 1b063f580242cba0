// ESRI ASCII grid (.asc). Header lines "key value" (keys case-insensitive, any order): ncols,
// nrows, xllcorner or xllcenter, yllcorner or yllcenter, cellsize, optional NODATA_value. Then
// nrows lines of ncols values; the first data line is the northernmost row (largest y), so data
// line k holds our iy = nrows - 1 - k, and value j holds ix = j. The writer stores NaN (and the
// infinities some analysis layers use) as NODATA_value.

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {
namespace {

constexpr double kDefaultNoData = -9999.0;

struct Line {
  int number = 0;  // 1-based
  std::string_view text;
};

std::vector<Line> splitLines(const std::string& text) {
  std::vector<Line> lines;
  std::size_t begin = 0;
  int number = 1;
  while (begin <= text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    lines.push_back({number++, std::string_view(text).substr(begin, end - begin)});
    begin = end + 1;
  }
  return lines;
}

std::string lineKey(int number) { return "line " + std::to_string(number); }

std::string gridText(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                     const std::string& path) {
  geometry.validate(path);
  TERRANAV_REQUIRE(layer.rows() == geometry.size_x && layer.cols() == geometry.size_y, path,
                   "layer", "layer size differs from the geometry",
                   toText(layer.rows()) + "x" + toText(layer.cols()));
  // NODATA must not collide with a real value: step away from -9999 if a cell holds it.
  double no_data = kDefaultNoData;
  const auto holds = [&layer](double v) { return (layer.array() == static_cast<float>(v)).any(); };
  while (holds(no_data)) no_data = no_data * 10.0 - 9.0;
  std::string out;
  out.reserve(static_cast<std::size_t>(layer.size()) * 10 + 256);
  out += "ncols " + std::to_string(geometry.size_x) + "\n";
  out += "nrows " + std::to_string(geometry.size_y) + "\n";
  out += "xllcorner " + io::doubleText(geometry.origin.x()) + "\n";
  out += "yllcorner " + io::doubleText(geometry.origin.y()) + "\n";
  out += "cellsize " + io::doubleText(geometry.resolution) + "\n";
  out += "NODATA_value " + io::doubleText(no_data) + "\n";
  const std::string no_data_text = io::doubleText(no_data);
  for (int iy = geometry.size_y - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < geometry.size_x; ++ix) {
      if (ix > 0) out += ' ';
      const float z = layer(ix, iy);
      out += std::isfinite(z) ? io::floatText(z) : no_data_text;
    }
    out += '\n';
  }
  return out;
}

using Header = std::map<std::string, double>;

// The header: lines whose first token starts with a letter, from lines[next] on; next ends at
// the first data line.
Header readHeader(const std::string& path, const std::vector<Line>& lines, std::size_t& next) {
  static const char* const kKeys[] = {"ncols",     "nrows",     "xllcorner", "xllcenter",
                                      "yllcorner", "yllcenter", "cellsize",  "nodata_value"};
  Header header;
  for (; next < lines.size(); ++next) {
    const auto tokens = io::splitWhitespace(lines[next].text);
    if (tokens.empty()) continue;
    if (!std::isalpha(static_cast<unsigned char>(tokens[0][0]))) break;
    const std::string key = io::lowerCase(tokens[0]);
    const bool known = std::find(std::begin(kKeys), std::end(kKeys), key) != std::end(kKeys);
    // Once the required keys are in, a word is a bad data value (e.g. "nan"), not a header key.
    if (!known && header.count("ncols") && header.count("nrows") && header.count("cellsize")) break;
    if (!known)
      throwInputError(path, lineKey(lines[next].number),
                      "unknown header key; valid keys are: ncols, nrows, xllcorner|xllcenter, "
                      "yllcorner|yllcenter, cellsize, NODATA_value",
                      std::string(tokens[0]));
    double value = 0.0;
    if (tokens.size() != 2 || !io::parseNumber(tokens[1], value))
      throwInputError(path, lineKey(lines[next].number) + ": " + std::string(tokens[0]),
                      "expected one finite number after the key", std::string(lines[next].text));
    if (!header.emplace(key, value).second)
      throwInputError(path, lineKey(lines[next].number), "header key given twice",
                      std::string(tokens[0]));
  }
  return header;
}

// The grid geometry the header describes, checked.
GridGeometry headerGeometry(const std::string& path, Header& header) {
  for (const char* key : {"ncols", "nrows", "cellsize"})
    TERRANAV_REQUIRE(header.count(key), path, "header", std::string("missing key ") + key, "");
  const auto exactlyOne = [&](const char* a, const char* b) {
    TERRANAV_REQUIRE(header.count(a) + header.count(b) == 1, path, "header",
                     std::string("expected exactly one of ") + a + " and " + b, "");
  };
  exactlyOne("xllcorner", "xllcenter");
  exactlyOne("yllcorner", "yllcenter");
  const double ncols = header["ncols"];
  const double nrows = header["nrows"];
  GridGeometry::checkSize(ncols, nrows, path, "ncols x nrows");
  const double cellsize = header["cellsize"];
  TERRANAV_REQUIRE(cellsize > 0.0, path, "cellsize", "must be positive", toText(cellsize));

  GridGeometry geometry;
  geometry.resolution = cellsize;
  geometry.size_x = static_cast<int>(ncols);
  geometry.size_y = static_cast<int>(nrows);
  geometry.origin.x() =
      header.count("xllcorner") ? header["xllcorner"] : header["xllcenter"] - 0.5 * cellsize;
  geometry.origin.y() =
      header.count("yllcorner") ? header["yllcorner"] : header["yllcenter"] - 0.5 * cellsize;
  geometry.validate(path);
  return geometry;
}

// The data rows from lines[next] on, north row first; NODATA_value becomes NaN.
Eigen::MatrixXf readRows(const std::string& path, const std::vector<Line>& lines, std::size_t next,
                         const GridGeometry& geometry, Header& header) {
  const bool has_no_data = header.count("nodata_value") > 0;
  const float no_data = has_no_data ? static_cast<float>(header["nodata_value"]) : 0.0f;
  Eigen::MatrixXf elevation(geometry.size_x, geometry.size_y);
  int row = 0;
  for (; next < lines.size(); ++next) {
    const auto tokens = io::splitWhitespace(lines[next].text);
    if (tokens.empty()) continue;
    const int number = lines[next].number;
    TERRANAV_REQUIRE(row < geometry.size_y, path, lineKey(number),
                     "more data rows than nrows = " + std::to_string(geometry.size_y),
                     std::string(tokens[0]));
    TERRANAV_REQUIRE(static_cast<int>(tokens.size()) == geometry.size_x, path, lineKey(number),
                     "data row " + std::to_string(row) + " has " + std::to_string(tokens.size()) +
                         " values but ncols is " + std::to_string(geometry.size_x),
                     std::to_string(tokens.size()));
    const int iy = geometry.size_y - 1 - row;
    for (int ix = 0; ix < geometry.size_x; ++ix) {
      float z = 0.0f;
      // NaN text is not ESRI: unknown cells must use NODATA_value.
      if (!io::parseNumber(tokens[ix], z))
        throwInputError(path, lineKey(number) + ", column " + std::to_string(ix + 1),
                        "expected a finite number (unknown cells use NODATA_value)",
                        std::string(tokens[ix]));
      elevation(ix, iy) =
          (has_no_data && z == no_data) ? std::numeric_limits<float>::quiet_NaN() : z;
    }
    ++row;
  }
  TERRANAV_REQUIRE(row == geometry.size_y, path, lineKey(lines.back().number),
                   "file ends after " + std::to_string(row) + " data rows but nrows is " +
                       std::to_string(geometry.size_y),
                   std::to_string(row));
  return elevation;
}

}  // namespace

ElevationMap loadAsciiGrid(const std::string& path) {
  const std::string text = readFile(path);
  const std::vector<Line> lines = splitLines(text);
  std::size_t next = 0;
  Header header = readHeader(path, lines, next);
  const GridGeometry geometry = headerGeometry(path, header);
  return ElevationMap(geometry, readRows(path, lines, next, geometry, header), path);
}

void saveAsciiGrid(const ElevationMap& map, const std::string& path) {
  writeFileAtomically(path, gridText(map.elevation(), map.geometry(), path));
}

void saveAsciiGridLayer(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                        const std::string& path) {
  writeFileAtomically(path, gridText(layer, geometry, path));
}

std::string encodeAsciiGridLayer(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                                 const std::string& path) {
  return gridText(layer, geometry, path);
}

}  // namespace terranav
