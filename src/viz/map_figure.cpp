#include "terranav/viz/map_figure.hpp"

namespace terranav::viz {

Figure layerFigure(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                   const LayerFigureSpec& spec, const Eigen::MatrixXf* relief) {
  FigureOptions options;
  options.width_px = spec.width_px;
  options.colour_bar = !spec.colour_bar_label.empty();
  options.title_space = !spec.title.empty();
  Figure figure(geometry, options);
  const Colormap colormap = Colormap::byName(spec.colormap);
  const ValueRange range = spec.range ? *spec.range : finiteRange(layer);
  figure.drawLayer(layer, colormap, range, relief);
  figure.drawAxes();
  if (options.colour_bar) figure.drawColorBar(colormap, range, spec.colour_bar_label);
  if (options.title_space) figure.drawTitle(spec.title);
  return figure;
}

LayerFigureSpec elevationSpec(const std::string& title, const ElevationMap& colours_from) {
  LayerFigureSpec spec;
  spec.title = title;
  spec.colour_bar_label = "elevation [m]";
  if (const auto range = colours_from.heightRange())
    spec.range = ValueRange{range->first, range->second};
  return spec;
}

Figure elevationFigure(const ElevationMap& map, const LayerFigureSpec& spec,
                       const HillshadeParams& hillshade) {
  const Eigen::MatrixXf relief = reliefShading(map.elevation(), map.resolution(), hillshade);
  return layerFigure(map.elevation(), map.geometry(), spec, &relief);
}

Rgba untraversableColour() { return {0.45, 0.05, 0.55, 0.45}; }

void drawUntraversable(Figure& figure, const MaskLayer& traversable) {
  figure.drawMask(traversable, 0, untraversableColour());
  if ((traversable.array() == 0).any()) {
    figure.addLegendEntry("untraversable", untraversableColour());
  }
}

MarkerStyle startMarkerStyle() {
  return {MarkerShape::kCircle, {0.0, 0.55, 0.0, 1.0}, {0.0, 0.0, 0.0, 1.0}, 8.0, 1.3};
}

MarkerStyle goalMarkerStyle() {
  return {MarkerShape::kCircle, {0.95, 0.05, 0.05, 1.0}, {0.0, 0.0, 0.0, 1.0}, 8.0, 1.3};
}

void drawPathGroup(Figure& figure, const std::vector<Path>& paths, const LineStyle& style,
                   const std::string& label) {
  for (const auto& path : paths) figure.drawPath(path, style);
  if (!label.empty()) figure.addLegendEntry(label, style);
}

void drawTasks(Figure& figure, const std::vector<NavTask>& tasks) {
  const MarkerStyle start = startMarkerStyle();
  const MarkerStyle goal = goalMarkerStyle();
  for (const auto& task : tasks) figure.drawMarker(task.start.position(), start);
  // A goal on top of a start (tasks chained along a route) is drawn smaller, so the green ring
  // of the start stays visible around it.
  MarkerStyle small_goal = goal;
  small_goal.radius_px = 0.6 * goal.radius_px;
  const double overlap_px = 0.5 * start.radius_px * figure.scale();
  for (const auto& task : tasks) {
    const Eigen::Vector2d g = figure.worldToPixel(task.goal.position());
    bool on_start = false;
    for (const auto& other : tasks) {
      on_start = on_start || (figure.worldToPixel(other.start.position()) - g).norm() < overlap_px;
    }
    figure.drawMarker(task.goal.position(), on_start ? small_goal : goal);
  }
  figure.addLegendEntry("start", start);
  figure.addLegendEntry("goal", goal);
}

}  // namespace terranav::viz
