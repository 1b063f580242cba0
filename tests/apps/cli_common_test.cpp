#include "cli_common.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "terranav/core/error.hpp"

namespace terranav::apps {
namespace {

// Runs an app on arguments (argv[0] included) and returns the exit code.
int run(CLI::App& app, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return runApp(app, static_cast<int>(argv.size()), argv.data());
}

TEST(CliCommonTest, OneLineJoinsLinesAndDropsTrailingNewlines) {
  EXPECT_EQ(oneLine("a\nb\r\nc\n\n"), "a; b; c");
  EXPECT_EQ(oneLine("plain"), "plain");
  EXPECT_EQ(oneLine("x\n\n\ny"), "x; y");
}

TEST(CliCommonTest, ParsePoseReadsTwoOrThreeNumbersAndNamesTheOption) {
  bool yaw_given = true;
  const Pose2 p = parsePose("1.5,-2", "plan", "--start", yaw_given);
  EXPECT_DOUBLE_EQ(p.x, 1.5);
  EXPECT_DOUBLE_EQ(p.y, -2.0);
  EXPECT_FALSE(yaw_given);
  EXPECT_DOUBLE_EQ(parsePose("0,0,0.5", "map", "--goal", yaw_given).yaw, 0.5);
  EXPECT_TRUE(yaw_given);
  // A yaw far outside a turn is wrapped: at 1e300 rad a step of 0.1 rad would not change it.
  EXPECT_NEAR(parsePose("0,0,7", "map", "--goal", yaw_given).yaw, 7.0 - 2.0 * M_PI, 1e-12);
  const double huge = parsePose("0,0,1e300", "map", "--goal", yaw_given).yaw;
  EXPECT_TRUE(huge > -M_PI && huge <= M_PI) << huge;
  for (const char* bad : {"1", "1,2,3,4", "1,x", "", "nan,1"}) {
    try {
      parsePose(bad, "map", "--goal", yaw_given);
      ADD_FAILURE() << "no error for '" << bad << "'";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find("map"), std::string::npos) << m;
      EXPECT_NE(m.find("--goal"), std::string::npos) << m;
    }
  }
}

TEST(CliCommonTest, RunAppMapsOutcomesToExitCodes) {
  CLI::App app{"test", "terranav"};
  app.require_subcommand(1);
  int value = 0;
  std::string mode;
  CLI::App* sub = app.add_subcommand("work", "does work");
  sub->add_option("--value", value);
  sub->add_option("--mode", mode);
  sub->callback([&]() {
    if (mode == "input") throwInputError("file.yaml", "key", "bad value", "7");
    if (mode == "other") throw std::runtime_error("disk full");
  });
  EXPECT_EQ(run(app, {"terranav", "work", "--value", "3"}), 0);
  EXPECT_EQ(value, 3);
  EXPECT_EQ(run(app, {"terranav", "work", "--help"}), 0);
  EXPECT_EQ(run(app, {"terranav", "work", "--value", "x"}), kExitInputError);
  EXPECT_EQ(run(app, {"terranav", "work", "--nope"}), kExitInputError);
  EXPECT_EQ(run(app, {"terranav", "wrok"}), kExitInputError);
  EXPECT_EQ(run(app, {"terranav", "work", "--mode", "input"}), kExitInputError);
  EXPECT_EQ(run(app, {"terranav", "work", "--mode", "other"}), kExitInputError);
}

TEST(CliCommonTest, LoadInputNamesAMissingFile) {
  try {
    loadInput("/nonexistent/terranav/map.asc", "");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/terranav/map.asc"), std::string::npos);
  }
  EXPECT_THROW(loadInput("/tmp", ""), InputError);
}

TEST(CliCommonTest, ProgressPrintsEachTenthOnce) {
  std::ostringstream out;
  ProgressPrinter progress(out, "trials", 20);
  for (long done = 0; done <= 20; ++done) progress.update(done);
  progress.update(20);
  const std::string text = out.str();
  int lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_EQ(lines, 10);
  EXPECT_NE(text.find("trials: 2/20"), std::string::npos);
  EXPECT_NE(text.find("trials: 20/20"), std::string::npos);
  EXPECT_EQ(text.find("trials: 3/20"), std::string::npos);

  std::ostringstream few;
  ProgressPrinter coarse(few, "tasks", 3);
  coarse.update(1);
  coarse.update(3);
  EXPECT_NE(few.str().find("tasks: 1/3"), std::string::npos);
  EXPECT_NE(few.str().find("tasks: 3/3"), std::string::npos);
  std::ostringstream none;
  ProgressPrinter empty(none, "nothing", 0);
  empty.update(5);
  EXPECT_TRUE(none.str().empty());
}

}  // namespace
}  // namespace terranav::apps
