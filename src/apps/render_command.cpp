// terranav render: the elevation of a map or scenario as a paper-style figure (colour map with
// hillshade, colour bar, metre axes) with optional overlays.

#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "commands.hpp"
#include "terranav/experiments/render_run.hpp"
#include "terranav/viz/colormap.hpp"

namespace terranav::apps {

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
  addIntegerOption(*cmd, "render", "--task", o->task_id, 0, std::numeric_limits<int>::max(),
                   "Mark only the task with this id");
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
  cmd->callback([o]() { runRender(*o, std::cout); });
}

}  // namespace terranav::apps
