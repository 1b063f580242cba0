// terranav render: the elevation of a map or scenario as a paper-style figure (colour map with
// hillshade, colour bar, metre axes) with optional overlays.

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/core/error.hpp"
#include "terranav/terrain/terrain_analysis.hpp"
#include "terranav/viz/map_figure.hpp"
#include "terranav/viz/path_csv.hpp"

namespace terranav::apps {

namespace {

struct RenderOptions {
  std::string input;
  std::string output;
  std::string authors_data;
  bool untraversable = false;
  bool tasks = false;
  int task_id = -1;
  std::vector<std::string> paths;
  std::string title;
  std::string colormap = "terrain";
  int width_px = 900;
  bool no_hillshade = false;
  std::vector<double> zrange;
};

void runRender(const RenderOptions& o) {
  const Scenario scenario = loadInput(o.input, o.authors_data);
  const ElevationMap& map = scenario.map;
  TERRANAV_REQUIRE(map.knownCount() > 0, o.input, "elevation", "map has no known cell", "");

  std::vector<NavTask> tasks;
  if (o.task_id >= 0) {
    for (const auto& t : scenario.tasks) {
      if (t.id == o.task_id) tasks.push_back(t);
    }
    TERRANAV_REQUIRE(!tasks.empty(), o.input, "--task",
                     scenario.tasks.empty()
                         ? std::string("the input has no tasks")
                         : "no task with this id (ids " + toText(scenario.tasks.front().id) +
                               " .. " + toText(scenario.tasks.back().id) + ")",
                     toText(o.task_id));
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
  std::cout << "wrote " << o.output << " (" << figure.widthPx() << " x " << figure.heightPx()
            << " px; " << map.sizeX() << " x " << map.sizeY() << " cells";
  if (!tasks.empty()) std::cout << ", " << tasks.size() << " task(s)";
  if (!paths.empty()) std::cout << ", " << paths.size() << " path(s)";
  std::cout << ")\n";
}

}  // namespace

void addRenderCommand(CLI::App& app) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a map or scenario: elevation with hillshade, colour bar, axes, overlays");
  addInputArgument(*cmd, o->input);
  cmd->add_option("-o,--output", o->output, "Output figure (.png; .svg and .pdf also work)")
      ->required()
      ->type_name("FILE.png");
  cmd->add_flag("--untraversable", o->untraversable,
                "Overlay untraversable cells (terrain analysis with default parameters)");
  cmd->add_flag("--tasks", o->tasks, "Mark the start (green) and goal (red) of every task");
  cmd->add_option("--task", o->task_id, "Mark only the task with this id")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--path", o->paths,
                  "Path CSV (header line, columns x,y[,yaw]); repeat for several paths")
      ->type_name("CSV")
      ->check(CLI::ExistingFile);
  cmd->add_option("--title", o->title, "Figure title (default: scenario or file name)")
      ->type_name("T");
  cmd->add_option("--width", o->width_px, "Figure width in pixels")
      ->type_name("PX")
      ->check(CLI::Range(200, 8000))
      ->capture_default_str();
  cmd->add_option("--colormap", o->colormap, "Elevation colour map")
      ->check(CLI::IsMember(viz::Colormap::names()))
      ->capture_default_str();
  cmd->add_option("--zrange", o->zrange,
                  "Colour range of the elevation in metres (default: the map's height range)")
      ->type_name("MIN MAX")
      ->expected(2);
  cmd->add_flag("--no-hillshade", o->no_hillshade, "Plain colours without hillshade");
  addAuthorsDataOption(*cmd, o->authors_data);
  cmd->callback([o]() { runRender(*o); });
}

}  // namespace terranav::apps
