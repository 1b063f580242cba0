#include "terranav/experiments/render_run.hpp"

#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "terranav/core/error.hpp"
#include "terranav/experiments/input.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav {

void runRender(const RenderOptions& o, std::ostream& out) {
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const ElevationMap& map = scenario.map;
  TERRANAV_REQUIRE(map.knownCount() > 0, o.input, "elevation", "map has no known cell", "");

  std::vector<NavTask> tasks;
  if (o.task_id >= 0) {
    tasks.push_back(findTask(scenario, o.input, o.task_id));
  } else if (o.tasks) {
    TERRANAV_REQUIRE(!scenario.tasks.empty(), o.input, "--tasks", "the input has no tasks", "");
    tasks = scenario.tasks;
  }
  std::vector<Path> paths;
  for (const auto& file : o.paths) paths.push_back(viz::readPathCsv(file));

  viz::LayerFigureSpec spec;
  spec.title = o.title.empty() ? displayName(scenario, o.input) : o.title;
  if (o.title.empty() && o.task_id >= 0) spec.title += ", task " + toText(o.task_id);
  spec.colour_bar_label = "elevation [m]";
  spec.colormap = o.colormap;
  spec.width_px = o.width_px;
  if (!o.zrange.empty()) {
    TERRANAV_REQUIRE(o.zrange[0] < o.zrange[1], o.input, "--zrange", "needs MIN < MAX",
                     toText(o.zrange[0]) + " " + toText(o.zrange[1]));
    spec.range = viz::ValueRange{o.zrange[0], o.zrange[1]};
  }
  viz::HillshadeParams shade;
  if (o.no_hillshade) shade.strength = 0.0;
  viz::Figure figure = viz::elevationFigure(map, spec, shade);

  if (o.untraversable) {
    TerrainAnalysisParams analysis;
    analysis.footprint_radius_m = scenario.robot.footprint_radius_m;
    const TerrainLayers layers = analyzeTerrain(map, analysis);
    viz::drawUntraversable(figure, layers.traversable);
  }
  for (std::size_t i = 0; i < paths.size(); ++i) {
    viz::LineStyle style;
    style.colour = viz::categoricalColour(static_cast<int>(i));
    style.width_px = 2.5;
    figure.drawPath(paths[i], style);
    figure.addLegendEntry(std::filesystem::path(o.paths[i]).stem().string(), style);
  }
  if (!tasks.empty()) viz::drawTasks(figure, tasks);
  figure.write(o.output);
  out << "wrote " << o.output << " (" << figure.widthPx() << " x " << figure.heightPx() << " px; "
      << map.sizeX() << " x " << map.sizeY() << " cells";
  if (!tasks.empty()) out << ", " << tasks.size() << " task(s)";
  if (!paths.empty()) out << ", " << paths.size() << " path(s)";
  out << ")\n";
}

}  // namespace terranav
