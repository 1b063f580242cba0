#include "terranav/viz/bar_chart.hpp"

#include <algorithm>
#include <cmath>

#include <cairo.h>

#include "cairo_support.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"

namespace terranav::viz {

namespace {

constexpr double kBaseWidth = 900.0;  // sizes below are given for this width
constexpr int kTickTarget = 6;
const Rgba kInk{0.10, 0.10, 0.10, 1.0};
const Rgba kNoteInk{0.25, 0.25, 0.25, 1.0};
const Rgba kBar{0.27, 0.47, 0.71, 1.0};
const Rgba kReference{0.80, 0.20, 0.10, 1.0};
const Rgba kGrid{0.86, 0.86, 0.86, 1.0};
const Rgba kStripe{0.955, 0.955, 0.955, 1.0};

// Font sizes (px at kBaseWidth).
constexpr double kTitleFont = 17.0;
constexpr double kLabelFont = 13.0;
constexpr double kNoteFont = 12.0;
constexpr double kAxisFont = 14.0;

// A reference line's label on the axis, in its row below the tick labels' row 0.
struct ReferenceLabel {
  double value;
  std::string text;
  double x0, x1;  // horizontal extent in pixels
  int row;
};

// Everything the drawing needs, computed once from the spec with a measuring context.
struct Plan {
  BarChartLayout layout;
  double scale = 1.0;
  double top = 0.0;  // height of the title band
  double row_h = 0.0;
  std::vector<double> ticks;
  double tick_step = 0.0;
  std::vector<bool> tick_label_shown;
  std::vector<ReferenceLabel> references;
  int label_rows = 1;  // rows of axis labels (ticks and reference lines)
  std::vector<double> note_x;
  std::vector<bool> note_inside;  // drawn in white inside the bar's end
};

void validate(const BarChartSpec& spec) {
  TERRANAV_REQUIRE(!spec.rows.empty(), "bar chart", "rows", "must hold at least one row", "0 rows");
  TERRANAV_REQUIRE(std::isfinite(spec.axis_min), "bar chart", "axis_min", "must be finite",
                   toText(spec.axis_min));
  TERRANAV_REQUIRE(
      std::isnan(spec.axis_max) || (std::isfinite(spec.axis_max) && spec.axis_max > spec.axis_min),
      "bar chart", "axis_max",
      "must be NaN (automatic) or finite and above axis_min = " + toText(spec.axis_min),
      toText(spec.axis_max));
  for (double v : spec.reference_lines)
    TERRANAV_REQUIRE(std::isfinite(v), "bar chart", "reference_lines", "must be finite", toText(v));
  TERRANAV_REQUIRE(spec.width_px >= 200 && spec.width_px <= 8000, "bar chart", "width_px",
                   "must be between 200 and 8000 pixels", toText(spec.width_px));
}

// axis_max, or a nice value above axis_min, the finite values and the reference lines with
// about 5 % margin (rounded up to a multiple of the tick step, so the axis ends on a tick).
double resolveAxisMax(const BarChartSpec& spec) {
  if (!std::isnan(spec.axis_max)) return spec.axis_max;
  double top = spec.axis_min;
  for (const BarRow& row : spec.rows)
    for (double v : {row.value, row.high})
      if (std::isfinite(v)) top = std::max(top, v);
  for (double v : spec.reference_lines) top = std::max(top, v);
  double span = top - spec.axis_min;
  if (span <= 0.0) span = 0.1 * std::max(1.0, std::abs(spec.axis_min));
  const double padded = spec.axis_min + 1.05 * span;
  const std::vector<double> ticks = niceTicks(spec.axis_min, padded, kTickTarget);
  if (ticks.size() < 2) return padded;
  const double step = ticks[1] - ticks[0];
  return std::max(padded, std::ceil(padded / step - 1e-9) * step);
}

// Decimals that show `value` exactly (up to 6), as the step formatTick expects.
double exactStep(double value) {
  for (int d = 0; d < 6; ++d) {
    const double scaled = value * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6) return std::pow(10.0, -d);
  }
  return 1e-6;
}

// Axis labels: reference lines first, each in the first row where it overlaps no other; tick
// labels in row 0 where they overlap no reference label.
void placeAxisLabels(const BarChartSpec& spec, const Pen& pen, Plan& plan) {
  const double lo = plan.layout.axis.min;
  const double span = plan.layout.axis.max - lo;
  const double hi = plan.layout.axis.max;
  const double left = plan.layout.plot.x0;
  const double plot_w = plan.layout.plot.width;
  const auto xOf = [&](double v) { return left + (v - lo) / span * plot_w; };
  plan.ticks = niceTicks(lo, hi, kTickTarget);
  plan.tick_step = plan.ticks.size() > 1 ? plan.ticks[1] - plan.ticks[0] : span;
  const double pad = pen.px(5.0);
  pen.font(kNoteFont, true);
  for (double v : spec.reference_lines) {
    if (v < lo || v > hi) continue;
    ReferenceLabel r{v, formatTick(v, std::min(plan.tick_step, exactStep(v))), 0, 0, 0};
    const double w = pen.textWidth(r.text);
    r.x0 = xOf(v) - w / 2;
    r.x1 = xOf(v) + w / 2;
    const auto clash = [&](const ReferenceLabel& o) {
      return o.row == r.row && r.x0 < o.x1 + pad && o.x0 < r.x1 + pad;
    };
    while (std::any_of(plan.references.begin(), plan.references.end(), clash)) ++r.row;
    plan.label_rows = std::max(plan.label_rows, r.row + 1);
    plan.references.push_back(r);
  }
  pen.font(kLabelFont);
  for (double v : plan.ticks) {
    const double w = pen.textWidth(formatTick(v, plan.tick_step));
    const double x0 = xOf(v) - w / 2;
    const double x1 = xOf(v) + w / 2;
    bool free = true;
    for (const ReferenceLabel& r : plan.references)
      free = free && !(r.row == 0 && x0 < r.x1 + pad && r.x0 < x1 + pad);
    plan.tick_label_shown.push_back(free);
  }
}

Plan makePlan(const BarChartSpec& spec, cairo_t* measure) {
  validate(spec);
  Plan plan;
  plan.scale = spec.width_px / kBaseWidth;
  const Pen pen{measure, plan.scale};
  BarChartLayout& layout = plan.layout;
  layout.width = spec.width_px;
  layout.axis = {spec.axis_min, resolveAxisMax(spec)};
  const double lo = layout.axis.min;
  const double hi = layout.axis.max;
  const double span = hi - lo;
  const double gap = pen.px(6.0);
  const double arrow = pen.px(9.0);
  const double edge = pen.px(10.0);  // free margin at the figure's right edge
  plan.top = spec.title.empty() ? pen.px(16.0) : pen.px(48.0);
  plan.row_h = pen.px(26.0);
  const double bar_h = pen.px(16.0);

  pen.font(kLabelFont);
  double label_w = 0.0;
  for (const BarRow& row : spec.rows) label_w = std::max(label_w, pen.textWidth(row.label));
  const double left = std::round(std::max(pen.px(40.0), pen.px(22.0) + label_w));

  // Right margin: the smallest that keeps every note right of its bar inside the figure, at
  // most half of what the labels leave (notes that still do not fit go inside their bar).
  pen.font(kNoteFont);
  std::vector<double> fraction(spec.rows.size(), 0.0), note_w(spec.rows.size(), 0.0);
  std::vector<double> note_fraction(spec.rows.size(), 0.0);  // the bar's or the whisker's end
  double right = pen.px(24.0);
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const double v = spec.rows[i].value;
    note_w[i] = pen.textWidth(spec.rows[i].note);
    if (std::isnan(v)) continue;
    fraction[i] = std::clamp((v - lo) / span, 0.0, 1.0);
    const double end = std::isfinite(spec.rows[i].high) ? std::max(v, spec.rows[i].high) : v;
    note_fraction[i] = std::clamp((end - lo) / span, 0.0, 1.0);
    const double room = spec.width_px - edge - left - gap - (v > hi ? arrow : 0.0) - note_w[i];
    if (note_fraction[i] > 0.0)
      right = std::max(right, spec.width_px - left - room / note_fraction[i]);
  }
  right = std::min(right, 0.5 * (spec.width_px - left));
  const double plot_w = std::floor(spec.width_px - left - right);
  const double plot_h = plan.row_h * spec.rows.size();
  layout.plot = {left, plan.top, plot_w, plot_h};

  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const double v = spec.rows[i].value;
    const double cy = plan.top + plan.row_h * (i + 0.5);
    layout.centre_y.push_back(cy);
    layout.bars.push_back({left, cy - bar_h / 2, std::round(fraction[i] * plot_w), bar_h});
    double x = left + gap + (v < lo ? arrow : 0.0);
    if (note_fraction[i] > 0.0)
      x = left + std::round(note_fraction[i] * plot_w) + gap + (v > hi ? arrow : 0.0);
    const bool fits = x + note_w[i] <= spec.width_px - pen.px(4.0);
    const bool inside = !fits && layout.bars[i].width >= note_w[i] + 2 * gap;
    plan.note_x.push_back(inside ? left + layout.bars[i].width - gap - note_w[i] : x);
    plan.note_inside.push_back(inside);
  }

  placeAxisLabels(spec, pen, plan);
  const double bottom = pen.px(14.0) + pen.px(19.0) * plan.label_rows + pen.px(34.0);
  layout.height = static_cast<int>(std::ceil(plan.top + plot_h + bottom));
  return plan;
}

// Plan for a spec, measured on a scratch surface.
Plan makePlan(const BarChartSpec& spec) {
  cairo_surface_t* scratch = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(scratch);
  struct Release {
    cairo_t* cr;
    cairo_surface_t* s;
    ~Release() {
      cairo_destroy(cr);
      cairo_surface_destroy(s);
    }
  } release{cr, scratch};
  return makePlan(spec, cr);
}

// Text: row labels, notes, tick and reference labels, the axis label, the title.
void drawText(const BarChartSpec& spec, const Plan& plan, const Pen& pen, cairo_t* cr) {
  const BarChartLayout& layout = plan.layout;
  const PixelRect& plot = layout.plot;
  const double lo = layout.axis.min;
  const double hi = layout.axis.max;
  const double plot_bottom = plot.y0 + plot.height;
  const auto xOf = [&](double v) { return plot.x0 + (v - lo) / (hi - lo) * plot.width; };
  const double tick = pen.px(5.0);
  pen.font(kLabelFont);
  for (std::size_t i = 0; i < spec.rows.size(); ++i)
    pen.text(spec.rows[i].label, plot.x0 - pen.px(10.0), layout.centre_y[i], 1.0, 0.5);
  const double label_top = plot_bottom + tick + pen.px(6.0);
  for (std::size_t i = 0; i < plan.ticks.size(); ++i)
    if (plan.tick_label_shown[i])
      pen.text(formatTick(plan.ticks[i], plan.tick_step), xOf(plan.ticks[i]), label_top, 0.5, 0.0);
  pen.font(kNoteFont);
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    if (!plan.note_inside[i]) {
      // The row's background behind the note, so reference and grid lines do not cross it.
      Rgba background = i % 2 ? kStripe : Rgba{1.0, 1.0, 1.0, 1.0};
      background.a = 0.85;
      pen.colour(background);
      cairo_rectangle(cr, plan.note_x[i] - pen.px(2.0), layout.centre_y[i] - pen.px(8.0),
                      pen.textWidth(spec.rows[i].note) + pen.px(4.0), pen.px(16.0));
      cairo_fill(cr);
    }
    pen.colour(plan.note_inside[i] ? Rgba{1.0, 1.0, 1.0, 1.0} : kNoteInk);
    pen.text(spec.rows[i].note, plan.note_x[i], layout.centre_y[i], 0.0, 0.5);
  }
  pen.font(kNoteFont, true);
  pen.colour(kReference);
  for (const ReferenceLabel& r : plan.references)
    pen.text(r.text, xOf(r.value), label_top + pen.px(19.0) * r.row, 0.5, 0.0);
  pen.colour(kInk);
  pen.font(kAxisFont);
  pen.text(spec.value_label, plot.x0 + plot.width / 2,
           label_top + pen.px(19.0) * plan.label_rows + pen.px(8.0), 0.5, 0.0);
  if (!spec.title.empty()) {
    // Centred on the figure; a title wider than the figure is set smaller until it fits.
    pen.font(kTitleFont, true);
    const double room = layout.width - pen.px(20.0);
    const double w = pen.textWidth(spec.title);
    if (w > room) cairo_set_font_size(cr, pen.px(kTitleFont) * room / w);
    pen.text(spec.title, layout.width / 2.0, plot.y0 - pen.px(18.0), 0.5, 1.0);
  }
}

// Interval whiskers with end caps, clipped to the axis.
void drawWhiskers(const BarChartSpec& spec, const BarChartLayout& layout, const Pen& pen,
                  cairo_t* cr) {
  const double lo = layout.axis.min, hi = layout.axis.max;
  const auto xOf = [&](double v) {
    return layout.plot.x0 + (v - lo) / (hi - lo) * layout.plot.width;
  };
  pen.colour(kInk);
  cairo_set_line_width(cr, pen.px(1.5));
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const BarRow& r = spec.rows[i];
    if (!std::isfinite(r.low) || !std::isfinite(r.high)) continue;
    const double x0 = xOf(std::clamp(r.low, lo, hi)), x1 = xOf(std::clamp(r.high, lo, hi));
    const double cy = layout.centre_y[i], cap = 0.25 * layout.bars[i].height;
    cairo_move_to(cr, x0, cy);
    cairo_line_to(cr, x1, cy);
    cairo_move_to(cr, x0, cy - cap);
    cairo_line_to(cr, x0, cy + cap);
    cairo_move_to(cr, x1, cy - cap);
    cairo_line_to(cr, x1, cy + cap);
  }
  cairo_stroke(cr);
}

void draw(const BarChartSpec& spec, const Plan& plan, cairo_t* cr) {
  const Pen pen{cr, plan.scale};
  const BarChartLayout& layout = plan.layout;
  const PixelRect& plot = layout.plot;
  const double lo = layout.axis.min;
  const double hi = layout.axis.max;
  const double plot_right = plot.x0 + plot.width;
  const double plot_bottom = plot.y0 + plot.height;
  const auto xOf = [&](double v) { return plot.x0 + (v - lo) / (hi - lo) * plot.width; };
  const double tick = pen.px(5.0);

  pen.colour({1.0, 1.0, 1.0, 1.0});
  cairo_paint(cr);
  // Every other row striped across label and plot, so a label leads the eye to its bar.
  pen.colour(kStripe);
  for (std::size_t i = 1; i < spec.rows.size(); i += 2)
    cairo_rectangle(cr, pen.px(6.0), plot.y0 + plan.row_h * i, plot_right - pen.px(6.0),
                    plan.row_h);
  cairo_fill(cr);
  pen.colour(kGrid);
  cairo_set_line_width(cr, pen.px(1.0));
  for (double v : plan.ticks) {
    cairo_move_to(cr, xOf(v), plot.y0);
    cairo_line_to(cr, xOf(v), plot_bottom);
  }
  cairo_stroke(cr);

  // Bars, with an arrowhead where the value lies beyond an axis end.
  pen.colour(kBar);
  const double arrow = pen.px(9.0);
  for (std::size_t i = 0; i < spec.rows.size(); ++i) {
    const PixelRect& b = layout.bars[i];
    const double v = spec.rows[i].value;
    const double half = 0.4 * b.height;
    const double cy = layout.centre_y[i];
    if (b.width > 0.0) cairo_rectangle(cr, b.x0, b.y0, b.width, b.height);
    if (v > hi) {
      cairo_move_to(cr, plot_right, cy - half);
      cairo_line_to(cr, plot_right + arrow, cy);
      cairo_line_to(cr, plot_right, cy + half);
      cairo_close_path(cr);
    } else if (v < lo) {
      cairo_move_to(cr, plot.x0 + arrow, cy - half);
      cairo_line_to(cr, plot.x0 + pen.px(1.0), cy);
      cairo_line_to(cr, plot.x0 + arrow, cy + half);
      cairo_close_path(cr);
    }
  }
  cairo_fill(cr);

  drawWhiskers(spec, layout, pen, cr);

  pen.colour(kReference);
  cairo_set_line_width(cr, pen.px(1.5));
  const double dashes[] = {pen.px(5.0), pen.px(3.5)};
  cairo_set_dash(cr, dashes, 2, 0.0);
  for (const ReferenceLabel& r : plan.references) {
    cairo_move_to(cr, xOf(r.value), plot.y0);
    cairo_line_to(cr, xOf(r.value), plot_bottom + tick);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);

  pen.colour(kInk);
  cairo_set_line_width(cr, pen.px(1.0));
  cairo_rectangle(cr, plot.x0, plot.y0, plot.width, plot.height);
  for (double v : plan.ticks) {
    cairo_move_to(cr, xOf(v), plot_bottom);
    cairo_line_to(cr, xOf(v), plot_bottom + tick);
  }
  cairo_stroke(cr);

  drawText(spec, plan, pen, cr);
}

}  // namespace

BarChartLayout barChartLayout(const BarChartSpec& spec) { return makePlan(spec).layout; }

std::string encodeBarChartPng(const BarChartSpec& spec) {
  const Plan plan = makePlan(spec);
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, plan.layout.width, plan.layout.height);
  cairo_t* cr = cairo_create(image);
  draw(spec, plan, cr);
  cairo_destroy(cr);
  return encodePngAndDestroy(image, "bar chart");
}

void writeBarChartPng(const BarChartSpec& spec, const std::string& path) {
  writeFileAtomically(path, encodeBarChartPng(spec));
}

}  // namespace terranav::viz
