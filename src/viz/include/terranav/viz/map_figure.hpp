#pragma once
// Ready-made map figures on top of Figure: a layer with colour map, optional hillshade, colour
// bar, axes and title, plus the overlays the experiments use (task start/goal markers, paths).

#include <optional>
#include <string>
#include <vector>

#include "terranav/terrain/elevation_map.hpp"
#include "terranav/terrain/map_io.hpp"
#include "terranav/viz/figure.hpp"

namespace terranav::viz {

/// What a layer figure shows and how.
struct LayerFigureSpec {
  std::string title;                 ///< drawn above the plot when not empty
  std::string colour_bar_label;      ///< e.g. "elevation [m]"; no colour bar when empty
  std::string colormap = "terrain";  ///< a Colormap::names() entry
  std::optional<ValueRange> range;   ///< colour range; default: the layer's finite range
  int width_px = 900;
};

/// A figure of one layer: colour map (times `relief` when given), colour bar, axes, title.
Figure layerFigure(const Eigen::MatrixXf& layer, const GridGeometry& geometry,
                   const LayerFigureSpec& spec, const Eigen::MatrixXf* relief = nullptr);

/// Spec of an elevation figure titled `title` whose colours span the height range of
/// `colours_from` (e.g. the ground truth, so a built map and the truth share one colour bar).
LayerFigureSpec elevationSpec(const std::string& title, const ElevationMap& colours_from);

/// The elevation of a map with hillshade (light from the north-west), colour bar in metres.
Figure elevationFigure(const ElevationMap& map, const LayerFigureSpec& spec,
                       const HillshadeParams& hillshade = {});

/// Colour of untraversable cells: translucent dark violet, readable over every terrain colour and
/// distinct from the green/red task markers.
Rgba untraversableColour();

/// Paints the cells with traversable == 0 in untraversableColour() and, if there are any, adds
/// the legend entry "untraversable".
void drawUntraversable(Figure& figure, const MaskLayer& traversable);

/// Marker style of task starts (green) and goals (red), as in the paper's Fig. 1.
MarkerStyle startMarkerStyle();
MarkerStyle goalMarkerStyle();

/// Draws a group of paths (e.g. one controller's trajectories over many tasks, the paper's
/// Fig. 2) in one style with a single legend entry `label` (none when empty).
void drawPathGroup(Figure& figure, const std::vector<Path>& paths, const LineStyle& style,
                   const std::string& label);

/// Draws the start and goal markers of tasks (goals over starts, smaller where a goal sits on a
/// start) and adds two legend entries.
void drawTasks(Figure& figure, const std::vector<NavTask>& tasks);

}  // namespace terranav::viz
