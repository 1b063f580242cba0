#include "terranav/viz/figure.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include "cairo_support.hpp"
#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"

namespace terranav::viz {

namespace {

constexpr double kBaseWidth = 900.0;  // sizes in the styles are given for this width
const Rgba kUnknownGrey{0.86, 0.86, 0.86, 1.0};
const Rgba kInk{0.10, 0.10, 0.10, 1.0};

std::uint32_t packPremultiplied(const Rgba& c) {
  auto channel = [&](double v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v * c.a, 0.0, 1.0) * 255.0));
  };
  const auto a = static_cast<std::uint32_t>(std::lround(std::clamp(c.a, 0.0, 1.0) * 255.0));
  return (a << 24) | (channel(c.r) << 16) | (channel(c.g) << 8) | channel(c.b);
}

struct LegendEntry {
  enum class Kind { kLine, kMarker, kPatch } kind;
  std::string label;
  LineStyle line;
  MarkerStyle marker;
  Rgba patch;
};

// Paints a premultiplied ARGB32 cell image (column ix, row = size_y - 1 - iy) into the plot area.
void paintCells(cairo_t* cr, cairo_surface_t* cells, const PixelRect& plot, int size_x, int size_y,
                cairo_filter_t filter) {
  cairo_save(cr);
  cairo_rectangle(cr, plot.x0, plot.y0, plot.width, plot.height);
  cairo_clip(cr);
  cairo_translate(cr, plot.x0, plot.y0);
  cairo_scale(cr, plot.width / size_x, plot.height / size_y);
  cairo_set_source_surface(cr, cells, 0.0, 0.0);
  cairo_pattern_t* pattern = cairo_get_source(cr);
  cairo_pattern_set_filter(pattern, filter);
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  cairo_paint(cr);
  cairo_restore(cr);
}

}  // namespace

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

  void markerPath(double x, double y, const MarkerStyle& style) {
    const double r = px(style.radius_px);
    cairo_new_path(cr);
    switch (style.shape) {
      case MarkerShape::kCircle:
        cairo_arc(cr, x, y, r, 0.0, 2.0 * M_PI);
        break;
      case MarkerShape::kSquare:
        cairo_rectangle(cr, x - r * 0.85, y - r * 0.85, 1.7 * r, 1.7 * r);
        break;
      case MarkerShape::kTriangle:
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x + 0.87 * r, y + 0.5 * r);
        cairo_line_to(cr, x - 0.87 * r, y + 0.5 * r);
        cairo_close_path(cr);
        break;
      case MarkerShape::kCross:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x + r, y - r);
        cairo_line_to(cr, x - r, y + r);
        break;
    }
  }

  void drawMarkerAt(double x, double y, const MarkerStyle& style) {
    markerPath(x, y, style);
    if (style.shape == MarkerShape::kCross) {
      setColour(cr, style.fill);
      cairo_set_line_width(cr, px(std::max(style.edge_width_px, 2.0)));
      cairo_stroke(cr);
      return;
    }
    setColour(cr, style.fill);
    cairo_fill_preserve(cr);
    setColour(cr, style.edge);
    cairo_set_line_width(cr, px(style.edge_width_px));
    cairo_stroke(cr);
  }

  void lineStyle(const LineStyle& style) {
    setColour(cr, style.colour);
    cairo_set_line_width(cr, px(style.width_px));
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    if (style.dashed) {
      const double dashes[] = {px(3.0 * style.width_px), px(2.0 * style.width_px)};
      cairo_set_dash(cr, dashes, 2, 0.0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0.0);
    }
  }

  void drawLegend() {
    if (legend.empty() || legend_drawn) return;
    legend_drawn = true;
    font(13.0);
    const double row = px(22.0);
    const double symbol_w = px(30.0);
    const double pad = px(8.0);
    double label_w = 0.0;
    for (const auto& e : legend) label_w = std::max(label_w, textWidth(e.label));
    const double box_w = pad + symbol_w + pad + label_w + pad;
    const double box_h = pad + row * legend.size() + pad * 0.5;
    // Candidate places inside the plot, in order of preference: the corners, then the middles
    // of the edges, then the centre; the first that covers the least wins.
    const double inset = px(8.0);
    const double xs[] = {plot.x0 + plot.width - box_w - inset, plot.x0 + inset,
                         plot.x0 + (plot.width - box_w) / 2};
    const double ys[] = {plot.y0 + inset, plot.y0 + plot.height - box_h - inset,
                         plot.y0 + (plot.height - box_h) / 2};
    const int order[][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 0}, {2, 1}, {0, 2}, {1, 2}, {2, 2}};
    double x0 = xs[0];
    double y0 = ys[0];
    long best = -1;
    const double margin = px(4.0);
    for (const auto& o : order) {
      const double cx = xs[o[0]];
      const double cy = ys[o[1]];
      long cost = 0;
      for (const auto& item : occupied) {
        const double r = item.radius + margin;
        if (item.p.x() > cx - r && item.p.x() < cx + box_w + r && item.p.y() > cy - r &&
            item.p.y() < cy + box_h + r) {
          cost += item.weight;
        }
      }
      if (best < 0 || cost < best) {
        best = cost;
        x0 = cx;
        y0 = cy;
      }
    }
    cairo_save(cr);
    cairo_rectangle(cr, x0, y0, box_w, box_h);
    cairo_set_source_rgba(cr, 1.0, 1.0, 1.0, 0.85);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.4, 0.4, 0.4, 1.0);
    cairo_set_line_width(cr, px(1.0));
    cairo_set_dash(cr, nullptr, 0, 0.0);
    cairo_stroke(cr);
    for (std::size_t i = 0; i < legend.size(); ++i) {
      const auto& e = legend[i];
      const double cy = y0 + pad + row * (i + 0.5);
      const double sx = x0 + pad;
      switch (e.kind) {
        case LegendEntry::Kind::kLine:
          lineStyle(e.line);
          cairo_move_to(cr, sx, cy);
          cairo_line_to(cr, sx + symbol_w, cy);
          cairo_stroke(cr);
          cairo_set_dash(cr, nullptr, 0, 0.0);
          break;
        case LegendEntry::Kind::kMarker: {
          MarkerStyle m = e.marker;
          m.radius_px = std::min(m.radius_px, 7.0);
          drawMarkerAt(sx + symbol_w / 2, cy, m);
          break;
        }
        case LegendEntry::Kind::kPatch:
          cairo_rectangle(cr, sx + px(4.0), cy - px(7.0), symbol_w - px(8.0), px(14.0));
          setColour(cr, e.patch);
          cairo_fill_preserve(cr);
          cairo_set_source_rgba(cr, 0.3, 0.3, 0.3, 1.0);
          cairo_set_line_width(cr, px(0.8));
          cairo_stroke(cr);
          break;
      }
      setColour(cr, kInk);
      font(13.0);
      text(e.label, sx + symbol_w + pad, cy, 0.0, 0.5);
    }
    cairo_restore(cr);
  }
};

ValueRange finiteRange(const Eigen::MatrixXf& layer) {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (Eigen::Index i = 0; i < layer.size(); ++i) {
    const double v = layer.data()[i];
    if (!std::isfinite(v)) continue;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!(lo <= hi)) return {0.0, 1.0};
  return {lo, hi};
}

std::vector<double> niceTicks(double min, double max, int target_count) {
  std::vector<double> ticks;
  if (!(max > min) || !std::isfinite(min) || !std::isfinite(max) || target_count < 1) {
    if (std::isfinite(min)) ticks.push_back(min);
    return ticks;
  }
  const double raw = (max - min) / target_count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  const double step = (norm < 1.5 ? 1.0 : norm < 3.0 ? 2.0 : norm < 7.0 ? 5.0 : 10.0) * magnitude;
  const double eps = step * 1e-6;
  for (double k = std::ceil((min - eps) / step); k * step <= max + eps; k += 1.0) {
    const double v = k * step;
    ticks.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return ticks;
}

std::string formatTick(double value, double step) {
  int decimals = 0;
  if (step > 0.0 && std::isfinite(step)) {
    decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
    // Steps such as 0.25 need one more decimal than their leading digit.
    auto scaled = [&](int d) { return step * std::pow(10.0, d); };
    while (decimals < 6 && std::abs(scaled(decimals) - std::round(scaled(decimals))) > 1e-6) {
      ++decimals;
    }
  }
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", std::min(decimals, 6), value);
  std::string s = buffer;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    // Print "-0.0" style zeros as plain zeros.
    bool all_zero = s.find_first_not_of("-0.") == std::string::npos;
    if (all_zero) s.erase(0, 1);
  }
  return s;
}

Eigen::MatrixXf reliefShading(const Eigen::MatrixXf& z, double resolution,
                              const HillshadeParams& params) {
  const Eigen::Index nx = z.rows();
  const Eigen::Index ny = z.cols();
  Eigen::MatrixXf relief(nx, ny);
  const double az = params.azimuth_deg * M_PI / 180.0;
  const double alt = params.altitude_deg * M_PI / 180.0;
  // Unit vector towards the light: azimuth clockwise from north (+y), so east (+x) = sin(az).
  const double lx = std::cos(alt) * std::sin(az);
  const double ly = std::cos(alt) * std::cos(az);
  const double lz = std::sin(alt);
  auto known = [&](Eigen::Index ix, Eigen::Index iy) {
    return ix >= 0 && iy >= 0 && ix < nx && iy < ny && std::isfinite(z(ix, iy));
  };
  // Central difference, one-sided when a neighbour is missing, zero when both are.
  auto derivative = [&](Eigen::Index ix, Eigen::Index iy, Eigen::Index dx, Eigen::Index dy) {
    const bool fwd = known(ix + dx, iy + dy);
    const bool back = known(ix - dx, iy - dy);
    if (fwd && back) return (z(ix + dx, iy + dy) - z(ix - dx, iy - dy)) / (2.0 * resolution);
    if (fwd) return (z(ix + dx, iy + dy) - z(ix, iy)) / resolution;
    if (back) return (z(ix, iy) - z(ix - dx, iy - dy)) / resolution;
    return 0.0;
  };
  for (Eigen::Index iy = 0; iy < ny; ++iy) {
    for (Eigen::Index ix = 0; ix < nx; ++ix) {
      if (!known(ix, iy)) {
        relief(ix, iy) = std::numeric_limits<float>::quiet_NaN();
        continue;
      }
      const double gx = params.z_factor * derivative(ix, iy, 1, 0);
      const double gy = params.z_factor * derivative(ix, iy, 0, 1);
      // Normal of z = f(x, y) is (-gx, -gy, 1) / |.|; Lambert: shade = max(0, n . l).
      const double shade =
          std::max(0.0, (-gx * lx - gy * ly + lz) / std::sqrt(gx * gx + gy * gy + 1.0));
      const double factor = 1.0 + params.strength * (shade / lz - 1.0);
      relief(ix, iy) = static_cast<float>(std::clamp(factor, 0.0, 1.0 / lz));
    }
  }
  return relief;
}

Figure::Figure(const GridGeometry& geometry, const FigureOptions& options)
    : impl_(std::make_unique<Impl>()) {
  geometry.validate("figure");
  TERRANAV_REQUIRE(options.width_px >= 200 && options.width_px <= 8000, "figure", "width_px",
                   "must be between 200 and 8000 pixels", toText(options.width_px));
  Impl& f = *impl_;
  f.geometry = geometry;
  f.options = options;
  f.scale = options.width_px / kBaseWidth;
  const double left = f.px(80.0);
  const double right = options.colour_bar ? f.px(135.0) : f.px(30.0);
  const double top = options.title_space ? f.px(48.0) : f.px(20.0);
  const double bottom = f.px(62.0);
  double plot_w = std::floor(options.width_px - left - right);
  double plot_h = std::round(plot_w * geometry.lengthY() / geometry.lengthX());
  const double max_plot_h = 1.4 * options.width_px;  // keep very tall maps readable
  if (plot_h > max_plot_h) {
    plot_h = max_plot_h;
    plot_w = std::round(plot_h * geometry.lengthX() / geometry.lengthY());
  }
  plot_h = std::max(plot_h, 1.0);
  f.width = options.width_px;
  f.height = static_cast<int>(std::ceil(top + plot_h + bottom));
  f.plot = {std::round(left), std::round(top), plot_w, plot_h};
  // Drawing is recorded, then replayed into a PNG image or an SVG/PDF document on output.
  const cairo_rectangle_t extents{0.0, 0.0, static_cast<double>(f.width),
                                  static_cast<double>(f.height)};
  f.surface = cairo_recording_surface_create(CAIRO_CONTENT_COLOR_ALPHA, &extents);
  f.cr = cairo_create(f.surface);
  cairo_set_source_rgb(f.cr, 1.0, 1.0, 1.0);
  cairo_paint(f.cr);
  // Unknown cells show this light grey through the layers.
  setColour(f.cr, kUnknownGrey);
  cairo_rectangle(f.cr, f.plot.x0, f.plot.y0, f.plot.width, f.plot.height);
  cairo_fill(f.cr);
}

Figure::~Figure() = default;
Figure::Figure(Figure&&) noexcept = default;
Figure& Figure::operator=(Figure&&) noexcept = default;

int Figure::widthPx() const { return impl_->width; }
int Figure::heightPx() const { return impl_->height; }
PixelRect Figure::plotArea() const { return impl_->plot; }
double Figure::scale() const { return impl_->scale; }

Eigen::Vector2d Figure::worldToPixel(const Eigen::Vector2d& p) const {
  const Impl& f = *impl_;
  const double u = (p.x() - f.geometry.origin.x()) / f.geometry.lengthX();
  const double v = (p.y() - f.geometry.origin.y()) / f.geometry.lengthY();
  return {f.plot.x0 + u * f.plot.width, f.plot.y0 + (1.0 - v) * f.plot.height};
}

void Figure::drawLayer(const Eigen::MatrixXf& values, const Colormap& colormap,
                       const ValueRange& range, const Eigen::MatrixXf* relief) {
  Impl& f = *impl_;
  const int nx = f.geometry.size_x;
  const int ny = f.geometry.size_y;
  TERRANAV_REQUIRE(values.rows() == nx && values.cols() == ny, "figure", "layer",
                   "layer size differs from the figure's grid",
                   toText(values.rows()) + " x " + toText(values.cols()));
  TERRANAV_REQUIRE(
      relief == nullptr || (relief->rows() == nx && relief->cols() == ny), "figure", "relief",
      "relief size differs from the figure's grid",
      toText(relief ? relief->rows() : 0) + " x " + toText(relief ? relief->cols() : 0));
  cairo_surface_t* cells = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, nx, ny);
  cairo_surface_flush(cells);
  unsigned char* data = cairo_image_surface_get_data(cells);
  const int stride = cairo_image_surface_get_stride(cells);
  for (int iy = 0; iy < ny; ++iy) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<long>(ny - 1 - iy) * stride);
    for (int ix = 0; ix < nx; ++ix) {
      const double v = values(ix, iy);
      if (std::isnan(v)) {
        row[ix] = 0;  // transparent: the unknown-grey background shows
        continue;
      }
      Rgba c = colormap.at(v, range.min, range.max);
      if (relief) {
        const double k = (*relief)(ix, iy);
        if (std::isfinite(k)) {
          c.r = std::min(1.0, c.r * k);
          c.g = std::min(1.0, c.g * k);
          c.b = std::min(1.0, c.b * k);
        }
      }
      row[ix] = packPremultiplied(c);
    }
  }
  cairo_surface_mark_dirty(cells);
  // Smooth when magnifying (a map figure, not a pixel grid); box-filtered when shrinking.
  paintCells(f.cr, cells, f.plot, nx, ny, CAIRO_FILTER_GOOD);
  cairo_surface_destroy(cells);
}

void Figure::drawMask(const MaskLayer& mask, std::uint8_t value, const Rgba& colour) {
  Impl& f = *impl_;
  const int nx = f.geometry.size_x;
  const int ny = f.geometry.size_y;
  TERRANAV_REQUIRE(mask.rows() == nx && mask.cols() == ny, "figure", "mask",
                   "mask size differs from the figure's grid",
                   toText(mask.rows()) + " x " + toText(mask.cols()));
  cairo_surface_t* cells = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, nx, ny);
  cairo_surface_flush(cells);
  unsigned char* data = cairo_image_surface_get_data(cells);
  const int stride = cairo_image_surface_get_stride(cells);
  const std::uint32_t packed = packPremultiplied(colour);
  for (int iy = 0; iy < ny; ++iy) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<long>(ny - 1 - iy) * stride);
    for (int ix = 0; ix < nx; ++ix) row[ix] = mask(ix, iy) == value ? packed : 0u;
  }
  cairo_surface_mark_dirty(cells);
  // Masks keep crisp cell edges.
  paintCells(f.cr, cells, f.plot, nx, ny, CAIRO_FILTER_NEAREST);
  cairo_surface_destroy(cells);
}

void Figure::drawMarker(const Eigen::Vector2d& point, const MarkerStyle& style) {
  const Eigen::Vector2d p = worldToPixel(point);
  impl_->occupied.push_back({p, impl_->px(style.radius_px), 10});
  cairo_save(impl_->cr);
  cairo_set_dash(impl_->cr, nullptr, 0, 0.0);
  impl_->drawMarkerAt(p.x(), p.y(), style);
  cairo_restore(impl_->cr);
}

void Figure::drawPolyline(const std::vector<Eigen::Vector2d>& points, const LineStyle& style) {
  if (points.size() < 2) return;
  Impl& f = *impl_;
  cairo_save(f.cr);
  cairo_rectangle(f.cr, f.plot.x0, f.plot.y0, f.plot.width, f.plot.height);
  cairo_clip(f.cr);
  f.lineStyle(style);
  cairo_new_path(f.cr);
  bool started = false;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero();
  for (const auto& q : points) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) {
      started = false;  // a non-finite point breaks the line
      continue;
    }
    const Eigen::Vector2d p = worldToPixel(q);
    // Remember the line every few pixels so long straight segments count for the legend.
    const double half_width = f.px(style.width_px) / 2;
    if (started) {
      const Eigen::Vector2d from = previous;
      const int steps = static_cast<int>((p - from).norm() / f.px(10.0));
      for (int k = 1; k <= steps && steps < 10000; ++k) {
        const Eigen::Vector2d mid = from + (p - from) * (static_cast<double>(k) / (steps + 1));
        f.occupied.push_back({mid, half_width, 1});
      }
    }
    f.occupied.push_back({p, half_width, 1});
    previous = p;
    if (started) {
      cairo_line_to(f.cr, p.x(), p.y());
    } else {
      cairo_move_to(f.cr, p.x(), p.y());
      started = true;
    }
  }
  cairo_stroke(f.cr);
  cairo_restore(f.cr);
}

void Figure::drawPath(const Path& path, const LineStyle& style) {
  std::vector<Eigen::Vector2d> points;
  points.reserve(path.size());
  for (const auto& pose : path) points.push_back(pose.position());
  drawPolyline(points, style);
}

void Figure::drawColorBar(const Colormap& colormap, const ValueRange& range,
                          const std::string& label) {
  Impl& f = *impl_;
  cairo_t* cr = f.cr;
  const double x0 = f.plot.x0 + f.plot.width + f.px(22.0);
  const double w = f.px(22.0);
  const double y0 = f.plot.y0;
  const double h = f.plot.height;
  constexpr int kSteps = 256;
  cairo_surface_t* bar = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, kSteps);
  cairo_surface_flush(bar);
  unsigned char* data = cairo_image_surface_get_data(bar);
  const int stride = cairo_image_surface_get_stride(bar);
  for (int i = 0; i < kSteps; ++i) {
    const double t = 1.0 - (i + 0.5) / kSteps;  // top of the bar = maximum
    *reinterpret_cast<std::uint32_t*>(data + static_cast<long>(i) * stride) =
        packPremultiplied(colormap.at(t));
  }
  cairo_surface_mark_dirty(bar);
  paintCells(cr, bar, {x0, y0, w, h}, 1, kSteps, CAIRO_FILTER_BILINEAR);
  cairo_surface_destroy(bar);

  cairo_save(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  setColour(cr, kInk);
  cairo_set_line_width(cr, f.px(1.0));
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_stroke(cr);
  f.font(13.0);
  const auto ticks = niceTicks(range.min, range.max, 6);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::abs(range.max - range.min);
  double max_label = 0.0;
  for (double v : ticks) {
    const double span = range.max - range.min;
    const double t = span > 0.0 ? (v - range.min) / span : 0.5;
    const double y = y0 + (1.0 - t) * h;
    cairo_move_to(cr, x0 + w, y);
    cairo_line_to(cr, x0 + w + f.px(5.0), y);
    cairo_stroke(cr);
    const std::string s = formatTick(v, step);
    max_label = std::max(max_label, f.textWidth(s));
    f.text(s, x0 + w + f.px(8.0), y, 0.0, 0.5);
  }
  f.font(14.0);
  f.text(label, x0 + w + f.px(14.0) + max_label + f.px(6.0), y0 + h / 2, 0.5, 1.0, M_PI / 2);
  cairo_restore(cr);
}

void Figure::drawAxes(const std::string& x_label, const std::string& y_label) {
  Impl& f = *impl_;
  cairo_t* cr = f.cr;
  const GridGeometry& g = f.geometry;
  cairo_save(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
  setColour(cr, kInk);
  cairo_set_line_width(cr, f.px(1.2));
  cairo_rectangle(cr, f.plot.x0, f.plot.y0, f.plot.width, f.plot.height);
  cairo_stroke(cr);
  f.font(13.0);
  const double tick = f.px(6.0);
  const int target_x = std::max(2, static_cast<int>(f.plot.width / f.px(110.0)));
  const auto xs = niceTicks(g.origin.x(), g.maxCorner().x(), target_x);
  const double x_step = xs.size() > 1 ? xs[1] - xs[0] : g.lengthX();
  for (double v : xs) {
    const double x = worldToPixel({v, g.origin.y()}).x();
    const double y = f.plot.y0 + f.plot.height;
    cairo_move_to(cr, x, y);
    cairo_line_to(cr, x, y + tick);
    cairo_stroke(cr);
    f.text(formatTick(v, x_step), x, y + tick + f.px(4.0), 0.5, 0.0);
  }
  const int target_y = std::max(2, static_cast<int>(f.plot.height / f.px(60.0)));
  const auto ys = niceTicks(g.origin.y(), g.maxCorner().y(), target_y);
  const double y_step = ys.size() > 1 ? ys[1] - ys[0] : g.lengthY();
  double max_label = 0.0;
  for (double v : ys) {
    const double y = worldToPixel({g.origin.x(), v}).y();
    cairo_move_to(cr, f.plot.x0, y);
    cairo_line_to(cr, f.plot.x0 - tick, y);
    cairo_stroke(cr);
    const std::string s = formatTick(v, y_step);
    max_label = std::max(max_label, f.textWidth(s));
    f.text(s, f.plot.x0 - tick - f.px(4.0), y, 1.0, 0.5);
  }
  f.font(14.0);
  f.text(x_label, f.plot.x0 + f.plot.width / 2, f.plot.y0 + f.plot.height + f.px(32.0), 0.5, 0.0);
  f.text(y_label, f.plot.x0 - tick - f.px(10.0) - max_label, f.plot.y0 + f.plot.height / 2, 0.5,
         1.0, -M_PI / 2);
  cairo_restore(cr);
}

void Figure::drawTitle(const std::string& title) {
  Impl& f = *impl_;
  cairo_save(f.cr);
  setColour(f.cr, kInk);
  f.font(17.0, true);
  f.text(title, f.plot.x0 + f.plot.width / 2, f.plot.y0 - f.px(14.0), 0.5, 1.0);
  cairo_restore(f.cr);
}

void Figure::addLegendEntry(const std::string& label, const LineStyle& style) {
  impl_->legend.push_back({LegendEntry::Kind::kLine, label, style, {}, {}});
}

void Figure::addLegendEntry(const std::string& label, const MarkerStyle& style) {
  impl_->legend.push_back({LegendEntry::Kind::kMarker, label, {}, style, {}});
}

void Figure::addLegendEntry(const std::string& label, const Rgba& patch) {
  impl_->legend.push_back({LegendEntry::Kind::kPatch, label, {}, {}, patch});
}

int Figure::legendEntryCount() const { return static_cast<int>(impl_->legend.size()); }

std::string Figure::encodePng() {
  impl_->drawLegend();
  cairo_surface_flush(impl_->surface);
  cairo_surface_t* image =
      cairo_image_surface_create(CAIRO_FORMAT_ARGB32, impl_->width, impl_->height);
  cairo_t* cr = cairo_create(image);
  cairo_set_source_surface(cr, impl_->surface, 0.0, 0.0);
  cairo_paint(cr);
  cairo_destroy(cr);
  return encodePngAndDestroy(image, "figure");
}

std::string Figure::encodeVector(const std::string& format) {
  TERRANAV_REQUIRE(format == "svg" || format == "pdf", "figure", "format", "expected svg or pdf",
                   format);
  impl_->drawLegend();
  cairo_surface_flush(impl_->surface);
  std::string bytes;
  // One figure pixel = one point, so the document has the PNG's proportions.
  cairo_surface_t* document =
      format == "svg"
          ? cairo_svg_surface_create_for_stream(appendToString, &bytes, impl_->width, impl_->height)
          : cairo_pdf_surface_create_for_stream(appendToString, &bytes, impl_->width,
                                                impl_->height);
  cairo_t* cr = cairo_create(document);
  cairo_set_source_surface(cr, impl_->surface, 0.0, 0.0);
  cairo_paint(cr);
  cairo_show_page(cr);
  cairo_destroy(cr);
  cairo_surface_finish(document);  // flushes the whole document into `bytes`
  const cairo_status_t status = cairo_surface_status(document);
  cairo_surface_destroy(document);
  TERRANAV_REQUIRE(status == CAIRO_STATUS_SUCCESS, "figure", format, "document encoding failed",
                   cairo_status_to_string(status));
  return bytes;
}

void Figure::writePng(const std::string& path) { writeFileAtomically(path, encodePng()); }

void Figure::write(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") {
    writePng(path);
  } else if (ext == ".svg" || ext == ".pdf") {
    writeFileAtomically(path, encodeVector(ext.substr(1)));
  } else {
    throwInputError(path, "output", "unknown figure format; expected .png, .svg or .pdf", ext);
  }
}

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
