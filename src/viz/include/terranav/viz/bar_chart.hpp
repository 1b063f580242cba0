#pragma once
// Horizontal bar charts: one labelled row per value, top to bottom, each bar running from the
// axis minimum to its value with a note beside it, dashed vertical reference lines, and an x axis
// with nice ticks; written atomically as PNG. Cairo stays inside the implementation.

#include <limits>
#include <string>
#include <vector>

#include "terranav/viz/figure.hpp"

namespace terranav::viz {

/// One row of a bar chart.
struct BarRow {
  std::string label;  ///< drawn left of the plot, right-aligned
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no bar (the note still shows)
  std::string note;  ///< drawn right of the bar's end, or at the plot's left when there is no bar
  /// An interval around the value (e.g. 95 % confidence), drawn as a whisker with end caps;
  /// NaN: none. The note then starts right of the whisker.
  double low = std::numeric_limits<double>::quiet_NaN();
  double high = std::numeric_limits<double>::quiet_NaN();
};

/// What a bar chart shows. Values off the axis are clipped at its ends and marked with a small
/// arrow pointing the way the value lies. The right margin widens (up to half the width right of
/// the labels) so that notes fit right of their bars; a note that still does not fit goes inside
/// its bar's end when the bar is long enough, else it is cut at the figure's edge.
struct BarChartSpec {
  std::string title;        ///< drawn above the plot when not empty
  std::string value_label;  ///< x axis label, e.g. "cost / Theta* cost"
  std::vector<BarRow> rows;
  double axis_min = 0.0;  ///< where every bar starts
  /// NaN: automatic, a nice value covering axis_min, every finite value and every reference
  /// line with about 5 % margin.
  double axis_max = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> reference_lines;  ///< dashed vertical lines, labelled on the axis
  int width_px = 900;                   ///< whole chart width; the height grows with the rows
};

/// Where a bar chart puts things, in pixels (x right, y down).
struct BarChartLayout {
  int width = 0;
  int height = 0;
  PixelRect plot;                ///< the axis box: axis_min at its left edge, axis_max at its right
  ValueRange axis;               ///< the value range of the x axis (axis_max resolved)
  std::vector<PixelRect> bars;   ///< per row; width 0 when the row has no bar
  std::vector<double> centre_y;  ///< per row, the row's vertical centre
};

/// The layout of a chart; throws InputError ("bar chart", key, value) for no rows, a non-finite
/// or inverted axis range, a non-finite reference line, or a width outside [200, 8000] px.
BarChartLayout barChartLayout(const BarChartSpec& spec);

/// The chart encoded as PNG (validated as barChartLayout does).
std::string encodeBarChartPng(const BarChartSpec& spec);

/// encodeBarChartPng() written atomically to `path` (temporary file, then rename).
void writeBarChartPng(const BarChartSpec& spec, const std::string& path);

}  // namespace terranav::viz
