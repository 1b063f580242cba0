#include "terranav/viz/map_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "terranav/core/error.hpp"

namespace terranav::viz {
namespace {

namespace fs = std::filesystem;

// A tilted plane z = 0.1 x on a 6 x 4 m grid: the elevation rises to the east.
ElevationMap tiltedPlane() {
  GridGeometry g;
  g.origin = Eigen::Vector2d(-3.0, -2.0);
  g.resolution = 0.1;
  g.size_x = 60;
  g.size_y = 40;
  Eigen::MatrixXf z(g.size_x, g.size_y);
  for (int iy = 0; iy < g.size_y; ++iy) {
    for (int ix = 0; ix < g.size_x; ++ix)
      z(ix, iy) = static_cast<float>(0.1 * g.cellCenter({ix, iy}).x());
  }
  return ElevationMap(g, z);
}

RasterImage render(Figure& figure, const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "terranav_map_figure_test";
  fs::create_directories(dir);
  const std::string file = (dir / (name + ".png")).string();
  figure.writePng(file);
  return readPng(file);
}

TEST(MapFigureTest, ElevationColoursFollowHeightAndTheColourBar) {
  const ElevationMap map = tiltedPlane();
  LayerFigureSpec spec;
  spec.title = "plane";
  spec.colour_bar_label = "elevation [m]";
  spec.width_px = 600;
  Figure figure = elevationFigure(map, spec);
  const RasterImage image = render(figure, "plane");
  EXPECT_EQ(image.width, 600);
  EXPECT_EQ(image.height, figure.heightPx());
  // A uniform slope is shaded uniformly, so luminance rises from west to east with the height.
  const Eigen::Vector2d west = figure.worldToPixel({-2.5, 0.0});
  const Eigen::Vector2d middle = figure.worldToPixel({0.0, 0.0});
  const Eigen::Vector2d east = figure.worldToPixel({2.5, 0.0});
  const double y_west = relativeLuminance(image.pixel(int(west.x()), int(west.y())));
  const double y_mid = relativeLuminance(image.pixel(int(middle.x()), int(middle.y())));
  const double y_east = relativeLuminance(image.pixel(int(east.x()), int(east.y())));
  EXPECT_LT(y_west, y_mid);
  EXPECT_LT(y_mid, y_east);
  // Along y (constant height) the colour does not change.
  const Eigen::Vector2d north = figure.worldToPixel({0.0, 1.5});
  const Rgba a = image.pixel(int(middle.x()), int(middle.y()));
  const Rgba b = image.pixel(int(north.x()), int(north.y()));
  EXPECT_NEAR(a.r, b.r, 0.01);
  EXPECT_NEAR(a.g, b.g, 0.01);
  EXPECT_NEAR(a.b, b.b, 0.01);
}

TEST(MapFigureTest, FixedRangeAndNoColourBar) {
  const ElevationMap map = tiltedPlane();
  LayerFigureSpec with_bar;
  with_bar.colour_bar_label = "elevation [m]";
  with_bar.width_px = 500;
  LayerFigureSpec without_bar = with_bar;
  without_bar.colour_bar_label.clear();
  without_bar.colormap = "grey";
  without_bar.range = ValueRange{-1.0, 1.0};
  Figure a = layerFigure(map.elevation(), map.geometry(), with_bar);
  Figure b = layerFigure(map.elevation(), map.geometry(), without_bar);
  // Without a colour bar the plot gets the room: it is wider, and so is the figure taller.
  EXPECT_GT(b.plotArea().width, a.plotArea().width);
  EXPECT_GT(b.heightPx(), a.heightPx());
  // Grey over [-1, 1]: heights -0.3 .. 0.3 stay mid grey, not the full black-to-white ramp.
  const RasterImage image = render(b, "grey_fixed");
  const Eigen::Vector2d west = b.worldToPixel({-2.95, 0.0});
  const Rgba c = image.pixel(int(west.x()) + 1, int(west.y()));
  EXPECT_NEAR(relativeLuminance(c), 0.35, 0.05);
  EXPECT_THROW(
      {
        LayerFigureSpec bad = with_bar;
        bad.colormap = "nope";
        layerFigure(map.elevation(), map.geometry(), bad);
      },
      InputError);
}

TEST(MapFigureTest, TasksAreGreenStartsAndRedGoalsWithLegend) {
  const ElevationMap map = tiltedPlane();
  LayerFigureSpec spec;
  spec.width_px = 600;
  Figure figure = elevationFigure(map, spec);
  std::vector<NavTask> tasks(1);
  tasks[0].start = {-2.0, -1.0, 0.0};
  tasks[0].goal = {2.0, 1.0, 0.0};
  drawTasks(figure, tasks);
  EXPECT_EQ(figure.legendEntryCount(), 2);
  const RasterImage image = render(figure, "tasks");
  const Eigen::Vector2d s = figure.worldToPixel({-2.0, -1.0});
  const Eigen::Vector2d g = figure.worldToPixel({2.0, 1.0});
  const Rgba start = image.pixel(int(s.x()), int(s.y()));
  const Rgba goal = image.pixel(int(g.x()), int(g.y()));
  EXPECT_GT(start.g, 0.4);
  EXPECT_LT(start.r, 0.1);
  EXPECT_GT(goal.r, 0.8);
  EXPECT_LT(goal.g, 0.2);
}

TEST(MapFigureTest, UntraversableCellsAreTintedAndListedOnlyWhenPresent) {
  const ElevationMap map = tiltedPlane();
  LayerFigureSpec spec;
  spec.width_px = 600;
  spec.colormap = "grey";
  const HillshadeParams no_shade{315.0, 45.0, 1.0, 0.0};
  Figure all_free = elevationFigure(map, spec, no_shade);
  drawUntraversable(all_free, MaskLayer::Ones(map.sizeX(), map.sizeY()));
  EXPECT_EQ(all_free.legendEntryCount(), 0);

  MaskLayer mask = MaskLayer::Ones(map.sizeX(), map.sizeY());
  mask.block(0, 0, 10, 10).setZero();  // x in [-3, -2), y in [-2, -1)
  Figure figure = elevationFigure(map, spec, no_shade);
  drawUntraversable(figure, mask);
  EXPECT_EQ(figure.legendEntryCount(), 1);
  const RasterImage image = render(figure, "untraversable");
  const Eigen::Vector2d blocked = figure.worldToPixel({-2.5, -1.5});
  const Eigen::Vector2d free = figure.worldToPixel({-2.5, 1.5});  // same height, not blocked
  const Rgba b = image.pixel(int(blocked.x()), int(blocked.y()));
  const Rgba f = image.pixel(int(free.x()), int(free.y()));
  EXPECT_NEAR(f.r, f.g, 0.01);  // grey
  EXPECT_GT(b.b - b.g, 0.1);    // violet tint
}

TEST(MapFigureTest, PathGroupsShareOneStyleAndOneLegendEntry) {
  const ElevationMap map = tiltedPlane();
  LayerFigureSpec spec;
  spec.width_px = 600;
  spec.colormap = "grey";
  Figure figure = elevationFigure(map, spec, HillshadeParams{315.0, 45.0, 1.0, 0.0});
  const std::vector<Path> group_a = {{{-2.5, -1.5, 0}, {2.5, -1.5, 0}},
                                     {{-2.5, -1.0, 0}, {2.5, -1.0, 0}}};
  const std::vector<Path> group_b = {{{-2.5, 1.0, 0}, {2.5, 1.0, 0}}};
  const LineStyle blue{{0.0, 0.0, 1.0, 1.0}, 4.0, false};
  const LineStyle magenta{{1.0, 0.0, 1.0, 1.0}, 4.0, false};
  drawPathGroup(figure, group_a, blue, "sr");
  drawPathGroup(figure, group_b, magenta, "st");
  drawPathGroup(figure, group_b, magenta, "");
  EXPECT_EQ(figure.legendEntryCount(), 2);
  const RasterImage image = render(figure, "groups");
  auto at = [&](double x, double y) {
    const Eigen::Vector2d p = figure.worldToPixel({x, y});
    return image.pixel(int(p.x()), int(p.y()));
  };
  for (double y : {-1.5, -1.0}) {
    const Rgba c = at(0.0, y);
    EXPECT_LT(c.r, 0.05);
    EXPECT_GT(c.b, 0.95);
  }
  const Rgba m = at(0.0, 1.0);
  EXPECT_GT(m.r, 0.95);
  EXPECT_LT(m.g, 0.05);
  EXPECT_GT(m.b, 0.95);
}

}  // namespace
}  // namespace terranav::viz
