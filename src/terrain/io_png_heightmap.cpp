// 16-bit greyscale PNG heightmaps with a YAML sidecar (same folder and stem, extension .yaml):
//   resolution: 0.05          # cell edge, m
//   origin: [-5.0, -5.0]      # minimum corner of the map, m
//   min_height: 0.0           # height of grey 0, m
//   max_height: 2.5           # height of grey 65535 (255 for 8-bit images), m
//   unknown_value: 0          # optional: grey level that marks unknown cells
// z = min_height + g / g_max (max_height - min_height). Image column j is our ix = j and image
// row k is our iy = height - 1 - k (row 0 = largest y). libpng reports errors through longjmp, so
// each libpng call sits in a function without C++ objects that need destruction after setjmp.

#include <png.h>

#include <algorithm>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/text_io.hpp"
#include "terranav/core/yaml_config.hpp"
#include "terranav/terrain/map_io.hpp"

namespace terranav {
namespace {

constexpr double kGreyMax16 = 65535.0;

struct GreyImage {
  int width = 0;
  int height = 0;
  int bit_depth = 0;
  std::vector<std::uint16_t> pixels;  // row-major, row 0 first
};

struct MemoryReader {
  const std::string* data = nullptr;
  std::size_t offset = 0;
};

struct PngErrorState {
  char message[256] = {0};
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngErrorState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message ? message : "libpng error");
  png_longjmp(png, 1);
}

void pngWarning(png_structp, png_const_charp) {}

void readFromMemory(png_structp png, png_bytep out, png_size_t length) {
  auto* reader = static_cast<MemoryReader*>(png_get_io_ptr(png));
  if (reader->offset + length > reader->data->size()) png_error(png, "truncated PNG data");
  std::memcpy(out, reader->data->data() + reader->offset, length);
  reader->offset += length;
}

void appendToString(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void flushNothing(png_structp) {}

// Decodes a greyscale PNG; returns false and fills `error` on failure. The image buffers are
// created before setjmp and outlive any longjmp back to it.
bool decodeGreyPng(const std::string& data, GreyImage& image, std::vector<png_bytep>& rows,
                   std::vector<png_byte>& buffer, PngErrorState& error) {
  MemoryReader reader{&data, 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  png_set_read_fn(png, &reader, readFromMemory);
  png_read_info(png, info);
  const png_uint_32 width = png_get_image_width(png, info);
  const png_uint_32 height = png_get_image_height(png, info);
  const int color_type = png_get_color_type(png, info);
  const int bit_depth = png_get_bit_depth(png, info);
  if (color_type != PNG_COLOR_TYPE_GRAY || (bit_depth != 8 && bit_depth != 16)) {
    std::snprintf(error.message, sizeof error.message,
                  "expected an 8- or 16-bit greyscale image without alpha (colour type %d, "
                  "%d bits)",
                  color_type, bit_depth);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  // The header alone decides the allocation: check it against the budget before decoding.
  const long long budget = sizeBudget().cells;
  if (static_cast<double>(width) * height > static_cast<double>(budget)) {
    std::snprintf(error.message, sizeof error.message,
                  "the header declares %u x %u pixels, above the size budget of %lld cells "
                  "(raise it with terranav --budget cells=N)",
                  static_cast<unsigned>(width), static_cast<unsigned>(height), budget);
    png_destroy_read_struct(&png, &info, nullptr);
    return false;
  }
  if (bit_depth == 16) png_set_swap(png);  // PNG stores big-endian; read host order
  png_read_update_info(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  buffer.resize(row_bytes * height);
  rows.resize(height);
  for (png_uint_32 k = 0; k < height; ++k) rows[k] = buffer.data() + k * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);

  image.width = static_cast<int>(width);
  image.height = static_cast<int>(height);
  image.bit_depth = bit_depth;
  image.pixels.resize(static_cast<std::size_t>(width) * height);
  for (png_uint_32 k = 0; k < height; ++k)
    for (png_uint_32 j = 0; j < width; ++j) {
      std::uint16_t g = 0;
      if (bit_depth == 16)
        std::memcpy(&g, rows[k] + 2 * j, 2);
      else
        g = rows[k][j];
      image.pixels[k * width + j] = g;
    }
  return true;
}

bool encodeGrey16Png(const GreyImage& image, std::vector<png_bytep>& rows,
                     std::vector<std::uint16_t>& buffer, std::string& out, PngErrorState& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, pngError, pngWarning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, &out, appendToString, flushNothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 16, PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_swap(png);  // host order in memory, big-endian in the file
  buffer = image.pixels;
  rows.resize(image.height);
  for (int k = 0; k < image.height; ++k)
    rows[k] =
        reinterpret_cast<png_bytep>(buffer.data() + static_cast<std::size_t>(k) * image.width);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string pngSidecarPath(const std::string& png_path) {
  std::filesystem::path p(png_path);
  p.replace_extension(".yaml");
  return p.string();
}

ElevationMap loadPngHeightmap(const std::string& path) {
  const std::string sidecar_path = pngSidecarPath(path);
  if (!std::filesystem::exists(sidecar_path))
    throwInputError(path, "sidecar",
                    "missing YAML sidecar with resolution, origin, min_height, max_height",
                    sidecar_path);
  const ConfigNode sidecar = ConfigNode::loadFile(sidecar_path);
  sidecar.allowOnly({"resolution", "origin", "min_height", "max_height", "unknown_value"});
  GridGeometry geometry;
  geometry.resolution = sidecar.require<double>("resolution");
  sidecar.check(geometry.resolution >= kMinResolutionM && geometry.resolution <= kMaxResolutionM,
                "resolution",
                "must be positive, from " + toText(kMinResolutionM) + " to " +
                    toText(kMaxResolutionM) + " m");
  const auto origin = sidecar.sequence("origin");
  sidecar.check(origin.size() == 2, "origin", "expected [x, y]");
  geometry.origin = Eigen::Vector2d(origin[0].as<double>(), origin[1].as<double>());
  const double min_height = sidecar.require<double>("min_height");
  const double max_height = sidecar.require<double>("max_height");
  sidecar.check(std::abs(min_height) <= kMaxExtentM, "min_height",
                "must be within " + toText(kMaxExtentM) + " m of zero");
  sidecar.check(std::abs(max_height) <= kMaxExtentM, "max_height",
                "must be within " + toText(kMaxExtentM) + " m of zero");
  sidecar.check(max_height >= min_height, "max_height", "must not be below min_height");
  long unknown_value = -1;
  if (sidecar.has("unknown_value")) {
    unknown_value = sidecar.require<long>("unknown_value");
    sidecar.check(unknown_value >= 0 && unknown_value <= 65535, "unknown_value",
                  "expected a grey level 0..65535");
  }

  const std::string data = readFile(path);
  GreyImage image;
  std::vector<png_bytep> rows;
  std::vector<png_byte> buffer;
  PngErrorState error;
  if (!decodeGreyPng(data, image, rows, buffer, error))
    throwInputError(path, "image", std::string("cannot decode PNG: ") + error.message);
  const double grey_max = image.bit_depth == 16 ? kGreyMax16 : 255.0;
  TERRANAV_REQUIRE(unknown_value <= grey_max, sidecar_path, "unknown_value",
                   "exceeds the image's largest grey level " + toText(grey_max),
                   toText(unknown_value));

  geometry.size_x = image.width;
  geometry.size_y = image.height;
  geometry.validate(sidecar_path);
  Eigen::MatrixXf elevation(geometry.size_x, geometry.size_y);
  const double scale = (max_height - min_height) / grey_max;
  for (int k = 0; k < image.height; ++k)
    for (int j = 0; j < image.width; ++j) {
      const std::uint16_t g = image.pixels[static_cast<std::size_t>(k) * image.width + j];
      elevation(j, image.height - 1 - k) = g == unknown_value
                                               ? std::numeric_limits<float>::quiet_NaN()
                                               : static_cast<float>(min_height + scale * g);
    }
  return ElevationMap(geometry, std::move(elevation), path);
}

void savePngHeightmap(const ElevationMap& map, const std::string& path) {
  TERRANAV_REQUIRE(map.sizeX() > 0 && map.sizeY() > 0, path, "map", "cannot save an empty map", "");
  const auto range = map.heightRange();
  const bool has_unknown = map.knownCount() < map.geometry().cellCount();
  double lo = range ? range->first : 0.0;
  const double hi = range ? range->second : 0.0;
  // With unknown cells, grey 0 marks unknown and the known heights take greys 1..65535: the
  // sidecar's min_height moves down by one grey step so the mapping stays one linear formula.
  const double first_grey = has_unknown ? 1.0 : 0.0;
  const double step = (hi - lo) / (kGreyMax16 - first_grey);
  if (has_unknown) lo -= step;
  const double top = has_unknown ? lo + kGreyMax16 * step : hi;

  GreyImage image;
  image.width = map.sizeX();
  image.height = map.sizeY();
  image.bit_depth = 16;
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int k = 0; k < image.height; ++k)
    for (int j = 0; j < image.width; ++j) {
      const float z = map.at(j, image.height - 1 - k);
      std::uint16_t g = 0;
      if (!std::isnan(z)) {
        const double level = step > 0.0 ? (z - lo) / step : first_grey;
        g = static_cast<std::uint16_t>(std::clamp(std::lround(level), static_cast<long>(first_grey),
                                                  static_cast<long>(kGreyMax16)));
      }
      image.pixels[static_cast<std::size_t>(k) * image.width + j] = g;
    }
  std::vector<png_bytep> rows;
  std::vector<std::uint16_t> buffer;
  std::string encoded;
  PngErrorState error;
  if (!encodeGrey16Png(image, rows, buffer, encoded, error))
    throwInputError(path, "image", std::string("cannot encode PNG: ") + error.message);

  std::string sidecar = "# Heightmap sidecar for " +
                        std::filesystem::path(path).filename().string() +
                        ": z = min_height + grey / 65535 * (max_height - min_height)\n";
  sidecar += "resolution: " + io::doubleText(map.resolution()) + "\n";
  sidecar += "origin: [" + io::doubleText(map.geometry().origin.x()) + ", " +
             io::doubleText(map.geometry().origin.y()) + "]\n";
  sidecar += "min_height: " + io::doubleText(lo) + "\n";
  sidecar += "max_height: " + io::doubleText(top) + "\n";
  if (has_unknown) sidecar += "unknown_value: 0\n";
  // Both or neither: a PNG beside a stale sidecar would read as wrong heights.
  AtomicFileSet files;
  files.add(path, std::move(encoded));
  files.add(pngSidecarPath(path), std::move(sidecar));
  files.commit();
}

}  // namespace terranav
