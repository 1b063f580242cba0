#pragma once
// Internal to the viz layer: the figure's state (a Cairo recording surface and what the legend
// needs), shared by figure.cpp and figure_legend.cpp.

#include <string>
#include <vector>

#include <cairo.h>

#include "cairo_support.hpp"
#include "terranav/viz/figure.hpp"

namespace terranav::viz {

/// Sizes in the styles are given for this width (px).
constexpr double kBaseWidth = 900.0;
/// Colour of unknown cells.
inline const Rgba kUnknownGrey{0.86, 0.86, 0.86, 1.0};
/// Colour of text and axes.
inline const Rgba kInk{0.10, 0.10, 0.10, 1.0};

/// One legend row: a line, a marker or a colour patch, and its label.
struct LegendEntry {
  enum class Kind { kLine, kMarker, kPatch } kind;
  std::string label;
  LineStyle line;
  MarkerStyle marker;
  Rgba patch;
};

/// The figure's state: geometry, layout, the recording surface and the legend.
struct Figure::Impl {
  GridGeometry geometry;
  FigureOptions options;
  double scale = 1.0;
  int width = 0;
  int height = 0;
  PixelRect plot;
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  std::vector<LegendEntry> legend;
  bool legend_drawn = false;
  // What the legend should not cover: drawn markers (weighty: a hidden marker loses
  // information) and points along polylines, in pixels.
  struct Occupied {
    Eigen::Vector2d p;
    double radius;
    long weight;
  };
  std::vector<Occupied> occupied;

  ~Impl() {
    if (cr) cairo_destroy(cr);
    if (surface) cairo_surface_destroy(surface);
  }

  double px(double base) const { return base * scale; }

  Pen pen() const { return {cr, scale}; }
  void font(double size_base, bool bold = false) { pen().font(size_base, bold); }
  void text(const std::string& s, double x, double y, double ax, double ay, double angle = 0.0) {
    pen().text(s, x, y, ax, ay, angle);
  }
  double textWidth(const std::string& s) { return pen().textWidth(s); }

  /// The path of a marker centred at (x, y) (px).
  void markerPath(double x, double y, const MarkerStyle& style);
  /// A filled and edged marker (crosses are stroked).
  void drawMarkerAt(double x, double y, const MarkerStyle& style);
  /// Sets colour, width, joins and dashes of a line style.
  void lineStyle(const LineStyle& style);
  /// The legend box, once, where it covers the least of what was drawn.
  void drawLegend();

 private:
  /// Top-left corner of the legend box (px) among the candidate places.
  Eigen::Vector2d legendCorner(double box_w, double box_h) const;
  /// One legend row's symbol centred vertically at cy, starting at sx.
  void drawLegendSymbol(const LegendEntry& e, double sx, double cy, double symbol_w);
};

}  // namespace terranav::viz
