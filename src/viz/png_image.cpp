#include "terranav/viz/figure.hpp"

#include <algorithm>
#include <cstdint>

#include <cairo.h>

#include "terranav/core/error.hpp"

namespace terranav::viz {

Rgba RasterImage::pixel(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 4;
  return {rgba[i] / 255.0, rgba[i + 1] / 255.0, rgba[i + 2] / 255.0, rgba[i + 3] / 255.0};
}

RasterImage readPng(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  const cairo_status_t status = cairo_surface_status(s);
  if (status != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    throwInputError(path, "png", "cannot read PNG", cairo_status_to_string(status));
  }
  cairo_surface_flush(s);
  RasterImage image;
  image.width = cairo_image_surface_get_width(s);
  image.height = cairo_image_surface_get_height(s);
  image.rgba.resize(static_cast<std::size_t>(image.width) * image.height * 4);
  const cairo_format_t format = cairo_image_surface_get_format(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < image.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<long>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint32_t p = row[x];
      const std::uint32_t a = format == CAIRO_FORMAT_RGB24 ? 255u : (p >> 24) & 0xffu;
      auto un = [a](std::uint32_t c) {  // undo premultiplication
        return static_cast<std::uint8_t>(
            a == 0 ? 0 : std::min<std::uint32_t>(255, (c * 255 + a / 2) / a));
      };
      const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 4;
      image.rgba[i] = un((p >> 16) & 0xffu);
      image.rgba[i + 1] = un((p >> 8) & 0xffu);
      image.rgba[i + 2] = un(p & 0xffu);
      image.rgba[i + 3] = static_cast<std::uint8_t>(a);
    }
  }
  cairo_surface_destroy(s);
  return image;
}

}  // namespace terranav::viz
