#pragma once
// A map or scenario as a paper-style elevation figure (`terranav render`): colour map with
// hillshade, colour bar, metre axes, optional tasks, untraversable cells and paths.

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace terranav {

/// What to render and where.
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

/// Renders the figure and writes it; one line about it goes to `out`.
void runRender(const RenderOptions& options, std::ostream& out);

}  // namespace terranav
