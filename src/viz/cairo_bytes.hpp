#pragma once
// Internal to the viz layer: Cairo output into memory, shared by the figure and the bar chart.

#include <string>

#include <cairo.h>

namespace terranav::viz {

/// cairo_write_func_t appending to the std::string passed as closure.
cairo_status_t appendToString(void* closure, const unsigned char* data, unsigned int length);

/// PNG bytes of an image surface, which it destroys; InputError naming `source` if Cairo fails.
std::string encodePngAndDestroy(cairo_surface_t* image, const char* source);

}  // namespace terranav::viz
