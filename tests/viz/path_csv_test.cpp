#include "terranav/viz/path_csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"

namespace terranav::viz {
namespace {

namespace fs = std::filesystem;

std::string writeTemp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "terranav_path_csv_test";
  fs::create_directories(dir);
  const std::string file = (dir / name).string();
  writeFileAtomically(file, text);
  return file;
}

std::string errorOf(const std::string& file) {
  try {
    readPathCsv(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST(PathCsvTest, RoundTripKeepsPoses) {
  const Path path = {{0.0, 0.0, 0.0}, {1.25, -0.5, 0.3}, {2.0, 3.0, -3.0}};
  const std::string file = writeTemp("round_trip.csv", "");
  writePathCsv(path, file);
  const Path back = readPathCsv(file);
  ASSERT_EQ(back.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_NEAR(back[i].x, path[i].x, 1e-6);
    EXPECT_NEAR(back[i].y, path[i].y, 1e-6);
    EXPECT_NEAR(back[i].yaw, path[i].yaw, 1e-6);
  }
}

TEST(PathCsvTest, ColumnsAreFoundByNameAndYawIsOptional) {
  const std::string file =
      writeTemp("extra.csv", "t, Y ,X,v\r\n0,1.5,-2.0,0.1\n\n1,2.5,-1.0,0.2\n");
  const Path path = readPathCsv(file);
  ASSERT_EQ(path.size(), 2u);
  EXPECT_DOUBLE_EQ(path[0].x, -2.0);
  EXPECT_DOUBLE_EQ(path[0].y, 1.5);
  EXPECT_DOUBLE_EQ(path[0].yaw, 0.0);
  EXPECT_DOUBLE_EQ(path[1].x, -1.0);
  EXPECT_DOUBLE_EQ(path[1].y, 2.5);
}

TEST(PathCsvTest, ErrorsNameFileLineAndValue) {
  const std::string bad_number = writeTemp("bad_number.csv", "x,y\n0,0\n1,1e\n");
  const std::string msg = errorOf(bad_number);
  EXPECT_NE(msg.find("bad_number.csv"), std::string::npos) << msg;
  EXPECT_NE(msg.find("line 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1e"), std::string::npos) << msg;

  const std::string no_header = writeTemp("no_header.csv", "0,0\n1,1\n");
  EXPECT_NE(errorOf(no_header).find("header"), std::string::npos);
  const std::string short_row = writeTemp("short_row.csv", "x,y,yaw\n0,0\n");
  EXPECT_NE(errorOf(short_row).find("line 2"), std::string::npos);
  const std::string empty = writeTemp("empty.csv", "\n\n");
  EXPECT_NE(errorOf(empty).find("empty"), std::string::npos);
  const std::string not_finite = writeTemp("nan.csv", "x,y\nnan,0\n");
  EXPECT_NE(errorOf(not_finite).find("nan"), std::string::npos);
  EXPECT_THROW(readPathCsv("/nonexistent/folder/path.csv"), InputError);
}

}  // namespace
}  // namespace terranav::viz
