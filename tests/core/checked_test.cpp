// Checked conversions, the size budget and the atomic file set (terranav/core/checked.hpp,
// atomic_file.hpp).

#include <filesystem>
#include <functional>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/checked.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/grid_geometry.hpp"

namespace terranav {
namespace {

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckedInteger, AcceptsWholeNumbersInRange) {
  EXPECT_EQ(checkedInteger(42.0, 0, 100, "f", "k"), 42);
  EXPECT_EQ(checkedInteger(std::string("1e3"), 0, 5000, "f", "k"), 1000);
  EXPECT_EQ(checkedInteger(std::string("9007199254740993"), 0,
                           std::numeric_limits<long long>::max(), "f", "k"),
            9007199254740993LL);  // exact, not through double
}

TEST(CheckedInteger, RejectsWhatWouldWrapOrTruncate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double v : {-1.0, 2.5, 1e300, nan, 4294967296.0}) {
    const std::string m = messageOf([&] { checkedInt(v, "scenario.yaml", "tasks.count"); });
    EXPECT_NE(m.find("scenario.yaml: tasks.count"), std::string::npos) << v << ": " << m;
  }
  EXPECT_NE(messageOf([] {
              checkedInteger(std::string("-1"), 0, 10, "plan", "--seed");
            }).find("plan: --seed"),
            std::string::npos);
  EXPECT_NE(messageOf([] { checkedIntFrom(99999999999LL, "t.xml", "id"); }).find("t.xml: id"),
            std::string::npos);
}

TEST(CheckedDuration, BoundsSeconds) {
  EXPECT_EQ(checkedDuration(1.5, "plan", "--time-limit").count(), 1'500'000'000LL);
  for (double v : {0.0, -1.0, 1e10, std::numeric_limits<double>::infinity()})
    EXPECT_NE(messageOf([&] { checkedDuration(v, "plan", "--time-limit"); }).find("--time-limit"),
              std::string::npos)
        << v;
}

TEST(ClampedIndex, ClampsInDoubleBeforeTheCast) {
  EXPECT_EQ(clampedIndex(1e9 * 1e9, 0, 99), 99);
  EXPECT_EQ(clampedIndex(-1e300, 0, 99), 0);
  EXPECT_EQ(clampedIndex(std::numeric_limits<double>::quiet_NaN(), 3, 99), 3);
  EXPECT_EQ(clampedIndex(17.9, 0, 99), 17);
}

TEST(SizeBudget, ParsesAndChecks) {
  SizeBudget b;
  b.parse("cells=2e8,tasks=5", "--budget");
  EXPECT_EQ(b.cells, 200'000'000);
  EXPECT_EQ(b.tasks, 5);
  EXPECT_NE(messageOf([&] { b.parse("magic=3", "--budget"); }).find("unknown budget"),
            std::string::npos);
  EXPECT_NE(messageOf([] {
              SizeBudget::require(11, 10, "bumps", "s.yaml", "count");
            }).find("--budget bumps=N"),
            std::string::npos);
  EXPECT_TRUE(messageOf([] { SizeBudget::require(10, 10, "bumps", "s.yaml", "count"); }).empty());
}

TEST(GridGeometry, RejectsImpossibleGrids) {
  EXPECT_NE(
      messageOf([] { GridGeometry::checkSize(1e5, 1e5, "m.png", "size"); }).find("size budget"),
      std::string::npos);
  GridGeometry g;
  g.size_x = g.size_y = 10;
  for (double r : {1e308, 1e-320, 0.0}) {
    g.resolution = r;
    EXPECT_NE(messageOf([&] { g.validate("m.asc"); }).find("m.asc: resolution"), std::string::npos);
  }
}

TEST(AtomicFileSet, WritesNothingWhenOneFileFails) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("terranav_fileset_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "blocked.yaml");  // a folder where a file should go
  AtomicFileSet files;
  files.add((dir / "m.png").string(), "png");
  files.add((dir / "blocked.yaml").string(), "sidecar");
  EXPECT_THROW(files.commit(), InputError);
  EXPECT_FALSE(fs::exists(dir / "m.png"));
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir))
    entries += e.path().filename() != "blocked.yaml";
  EXPECT_EQ(entries, 0u);  // no temporary left behind
  AtomicFileSet ok;
  ok.add((dir / "a.txt").string(), "a");
  ok.add((dir / "b.txt").string(), "b");
  ok.commit();
  EXPECT_EQ(readFile((dir / "b.txt").string()), "b");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terranav
