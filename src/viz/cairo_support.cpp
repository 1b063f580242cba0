#include "cairo_support.hpp"

#include "terranav/core/error.hpp"

namespace terranav::viz {

cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::string encodePngAndDestroy(cairo_surface_t* image, const char* source) {
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(image, appendToString, &bytes);
  cairo_surface_destroy(image);
  TERRANAV_REQUIRE(status == CAIRO_STATUS_SUCCESS, source, "png", "PNG encoding failed",
                   cairo_status_to_string(status));
  return bytes;
}

}  // namespace terranav::viz
