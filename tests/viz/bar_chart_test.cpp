#include "terranav/viz/bar_chart.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <string>

#include "../terrain/test_support.hpp"
#include "terranav/core/error.hpp"

namespace terranav::viz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

BarChartSpec threeRows() {
  BarChartSpec spec;
  spec.title = "planners: cost relative to Theta*";
  spec.value_label = "cost / Theta* cost";
  spec.rows = {{"thetastar", 1.0, "100 % solved, median 0.010 s"},
               {"rrtstar", 1.2, "100 % solved, median 1.000 s"},
               {"abitstar", kNaN, "0 % solved, median 1.000 s, crashed"}};
  spec.axis_min = 0.95;
  spec.reference_lines = {1.0, 1.05};
  return spec;
}

// The bar colour (steel blue), told apart from ink, notes, stripes, grid and reference lines.
bool isBar(const Rgba& c) {
  return std::abs(c.r - 0.27) < 0.06 && std::abs(c.g - 0.47) < 0.06 && std::abs(c.b - 0.71) < 0.06;
}

bool isReference(const Rgba& c) { return c.r > 0.6 && c.g < 0.45 && c.b < 0.4; }

// Rightmost bar-coloured pixel on a row's centre line, or -1 when there is none.
int barEnd(const RasterImage& image, double centre_y) {
  const int y = static_cast<int>(centre_y);
  int end = -1;
  for (int x = 0; x < image.width; ++x)
    if (isBar(image.pixel(x, y))) end = x;
  return end;
}

class BarChartTest : public TempFolderTest {
 protected:
  RasterImage render(const BarChartSpec& spec) {
    const std::string file = path("chart.png");
    writeBarChartPng(spec, file);
    return readPng(file);
  }
};

TEST_F(BarChartTest, PngHasTheSignatureAndTheLayoutSize) {
  const BarChartSpec spec = threeRows();
  const std::string png = encodeBarChartPng(spec);
  ASSERT_GT(png.size(), 2000u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const BarChartLayout layout = barChartLayout(spec);
  const RasterImage image = render(spec);
  EXPECT_EQ(image.width, 900);
  EXPECT_EQ(image.height, layout.height);
  EXPECT_GT(image.height, 150);
  EXPECT_LT(image.height, 400);
  // The plot lies inside the figure, with room for the labels at its left.
  EXPECT_GT(layout.plot.x0, 60.0);
  EXPECT_LT(layout.plot.x0 + layout.plot.width, 900.0);
  EXPECT_LT(layout.plot.y0 + layout.plot.height, layout.height - 40.0);
}

TEST_F(BarChartTest, HeightGrowsWithTheRowsAndWidthScales) {
  BarChartSpec spec = threeRows();
  const int three = barChartLayout(spec).height;
  for (int i = 0; i < 10; ++i) spec.rows.push_back({"extra" + std::to_string(i), 1.1, ""});
  const BarChartLayout thirteen = barChartLayout(spec);
  EXPECT_NEAR(thirteen.height - three, 10 * (thirteen.centre_y[1] - thirteen.centre_y[0]), 1.0);
  spec.width_px = 1800;
  const BarChartLayout wide = barChartLayout(spec);
  EXPECT_EQ(wide.width, 1800);
  EXPECT_NEAR(wide.height, 2 * thirteen.height, 2.0);
}

TEST_F(BarChartTest, LargerValueDrawsALongerBarAndNaNDrawsNone) {
  const BarChartSpec spec = threeRows();
  const BarChartLayout layout = barChartLayout(spec);
  const RasterImage image = render(spec);
  const int theta = barEnd(image, layout.centre_y[0]);
  const int rrtstar = barEnd(image, layout.centre_y[1]);
  EXPECT_GT(theta, layout.plot.x0 + 5);
  EXPECT_GT(rrtstar, theta + 20);
  EXPECT_EQ(barEnd(image, layout.centre_y[2]), -1);
  EXPECT_EQ(layout.bars[2].width, 0.0);
  // The pixels agree with the layout, and the layout with the axis.
  EXPECT_NEAR(theta + 1, layout.bars[0].x0 + layout.bars[0].width, 1.5);
  EXPECT_NEAR(rrtstar + 1, layout.bars[1].x0 + layout.bars[1].width, 1.5);
  const double per_unit = layout.plot.width / (layout.axis.max - layout.axis.min);
  EXPECT_NEAR(layout.bars[1].width, (1.2 - 0.95) * per_unit, 1.0);
  EXPECT_EQ(layout.bars[1].x0, layout.plot.x0);
}

TEST_F(BarChartTest, AutomaticAxisCoversValuesAndReferenceLinesWithMargin) {
  BarChartSpec spec = threeRows();
  BarChartLayout layout = barChartLayout(spec);
  EXPECT_EQ(layout.axis.min, 0.95);
  EXPECT_GE(layout.axis.max, 1.2 + 0.05 * 0.25 - 1e-9);
  EXPECT_LE(layout.axis.max, 1.4);
  spec.rows = {{"a", kNaN, "unsolved"}};  // only the reference lines set the range
  layout = barChartLayout(spec);
  EXPECT_GT(layout.axis.max, 1.05);
  EXPECT_LE(layout.axis.max, 1.2);
}

TEST_F(BarChartTest, ValuesOffTheAxisAreClippedWithAnArrow) {
  BarChartSpec spec = threeRows();
  spec.axis_max = 1.1;
  spec.rows = {{"high", 3.0, "far off"}, {"low", 0.5, "below"}, {"mid", 1.05, "inside"}};
  const BarChartLayout layout = barChartLayout(spec);
  EXPECT_EQ(layout.axis.max, 1.1);
  EXPECT_EQ(layout.bars[0].width, layout.plot.width);
  EXPECT_EQ(layout.bars[1].width, 0.0);
  const RasterImage image = render(spec);
  const int right = static_cast<int>(layout.plot.x0 + layout.plot.width);
  // The arrowhead beyond the right end of the axis, the bar's colour.
  EXPECT_TRUE(isBar(image.pixel(right + 3, static_cast<int>(layout.centre_y[0]))));
  // The low value: an arrowhead at the axis start pointing left, no bar behind it.
  const int low = barEnd(image, layout.centre_y[1]);
  EXPECT_GT(low, layout.plot.x0);
  EXPECT_LT(low, layout.plot.x0 + 12);
}

TEST_F(BarChartTest, ReferenceLinesAreDrawnAtTheirValues) {
  const BarChartSpec spec = threeRows();
  const BarChartLayout layout = barChartLayout(spec);
  const RasterImage image = render(spec);
  const double per_unit = layout.plot.width / (layout.axis.max - layout.axis.min);
  const int x = static_cast<int>(layout.plot.x0 + (1.05 - 0.95) * per_unit);
  int red = 0;
  for (int y = static_cast<int>(layout.plot.y0); y < layout.plot.y0 + layout.plot.height; ++y)
    red += isReference(image.pixel(x, y)) || isReference(image.pixel(x + 1, y)) ? 1 : 0;
  EXPECT_GT(red, layout.plot.height / 3);  // dashed: more than a third of the column
}

// Both entry points reject the spec with a message naming the chart, the key and the value.
void expectRejected(const BarChartSpec& spec, std::initializer_list<std::string> fragments) {
  expectInputError([&] { barChartLayout(spec); }, fragments);
  expectInputError([&] { encodeBarChartPng(spec); }, fragments);
}

TEST_F(BarChartTest, BadInputNamesTheKeyAndTheValue) {
  BarChartSpec spec = threeRows();
  spec.rows.clear();
  expectRejected(spec, {"bar chart", "rows", "0 rows"});
  spec = threeRows();
  spec.axis_min = std::numeric_limits<double>::infinity();
  expectRejected(spec, {"bar chart", "axis_min", "inf"});
  spec = threeRows();
  spec.axis_max = 0.9;
  expectRejected(spec, {"bar chart", "axis_max", "0.9", "0.95"});
  spec.axis_max = std::numeric_limits<double>::infinity();
  expectRejected(spec, {"bar chart", "axis_max", "inf"});
  spec = threeRows();
  spec.reference_lines.push_back(kNaN);
  expectRejected(spec, {"bar chart", "reference_lines", "nan"});
  spec = threeRows();
  spec.width_px = 199;
  expectRejected(spec, {"bar chart", "width_px", "199"});
  spec.width_px = 8001;
  expectRejected(spec, {"bar chart", "width_px", "8001"});
  spec.width_px = 200;
  EXPECT_NO_THROW(encodeBarChartPng(spec));
}

TEST_F(BarChartTest, AnIntervalIsAWhiskerWithCapsAtItsEnds) {
  BarChartSpec spec;
  spec.axis_max = 100.0;
  BarRow row{"a", 50.0, "50 %"};
  row.low = 30.0;
  row.high = 80.0;
  spec.rows = {row, {"b", 50.0, "no interval"}};
  const BarChartLayout layout = barChartLayout(spec);
  const RasterImage image = render(spec);
  const double per_unit = layout.plot.width / 100.0;
  const int y = static_cast<int>(layout.centre_y[0]);
  const auto dark = [&](int x, int yy) {  // ink, possibly anti-aliased over a pixel edge
    for (int dy = -1; dy <= 1; ++dy) {
      const Rgba c = image.pixel(x, yy + dy);
      if (c.r < 0.5 && c.g < 0.5 && c.b < 0.5) return true;
    }
    return false;
  };
  // The whisker runs on past the bar's end to the high value, and the cap stands above the line.
  const int high_x = static_cast<int>(std::lround(layout.plot.x0 + 80.0 * per_unit));
  const int cap_y = y - static_cast<int>(0.2 * layout.bars[0].height);
  bool line = false, cap = false;
  for (int dx = -2; dx <= 2; ++dx) {
    line |= dark(high_x - 20 + dx, y);
    cap |= dark(high_x + dx, cap_y);
  }
  EXPECT_TRUE(line);
  EXPECT_TRUE(cap);
  // The row without an interval has nothing dark past its bar.
  const int y_b = static_cast<int>(layout.centre_y[1]);
  bool any = false;
  for (int dx = -2; dx <= 2; ++dx) any |= dark(high_x - 20 + dx, y_b);
  EXPECT_FALSE(any);
}

}  // namespace
}  // namespace terranav::viz
