#pragma once
// Shared by the terrain tests: a fixture with a fresh folder per test (removed afterwards),
// the authors' data folder from the environment, an InputError expectation, and maps of
// analytic functions.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "terranav/core/error.hpp"
#include "terranav/terrain/elevation_map.hpp"

namespace terranav {

class TempFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("terranav_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `text` to <folder>/<name> (creating sub-folders) and returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = dir_ / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  /// Path of <folder>/<name>.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

/// $TERRANAV_AUTHORS_DATA, or "" when unset (tests that need it skip with a message).
inline std::string authorsDataDir() {
  const char* env = std::getenv("TERRANAV_AUTHORS_DATA");
  return env ? env : "";
}

/// Factor on the wall-clock budgets tests give anytime planners: $TERRANAV_TEST_TIME_SCALE
/// (tests/CMakeLists.txt sets it: 5 in a sanitizer build, as instrumented code runs several
/// times slower; 1 otherwise).
inline double testTimeScale() {
  const char* env = std::getenv("TERRANAV_TEST_TIME_SCALE");
  const double scale = env ? std::atof(env) : 1.0;
  return scale >= 1.0 ? scale : 1.0;
}

/// The message of the InputError that f() throws, or "no error".
template <typename F>
std::string inputErrorOf(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Expects `message` to contain every part.
inline void expectMentions(const std::string& message, std::initializer_list<const char*> parts) {
  for (const char* part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
}

/// Expects f() to throw InputError whose message contains every fragment.
template <typename F>
void expectInputError(F&& f, std::initializer_list<std::string> fragments) {
  try {
    f();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const auto& fragment : fragments)
      EXPECT_NE(what.find(fragment), std::string::npos) << "'" << fragment << "' not in: " << what;
  }
}

/// Map of nx x ny cells of `res` from `origin` whose cell (ix, iy) holds f(x, y) at its centre.
inline ElevationMap makeMap(int nx, int ny, double res, const Eigen::Vector2d& origin,
                            const std::function<double(double, double)>& f) {
  GridGeometry g;
  g.origin = origin;
  g.resolution = res;
  g.size_x = nx;
  g.size_y = ny;
  ElevationMap map(g);
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) {
      const Eigen::Vector2d p = g.cellCenter({ix, iy});
      map.at(ix, iy) = static_cast<float>(f(p.x(), p.y()));
    }
  return map;
}

}  // namespace terranav
