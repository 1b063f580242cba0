// The OMPL .log written for a benchmark (grid and sampling planners side by side) has OMPL's
// version line and loads with ompl_benchmark_statistics (package ompl-demos) into SQLite.

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include "terranav/core/atomic_file.hpp"
#include "terranav/planners/global/ompl_adapter.hpp"

namespace terranav {
namespace {

TEST(OmplBenchmarkLog, LoadsWithOmplBenchmarkStatistics) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  GridGeometry g;
  g.resolution = 0.05;
  g.size_x = 60;
  g.size_y = 60;
  const TerrainPlanningContext ctx(ElevationMap(g, Eigen::MatrixXf::Zero(60, 60)), {});
  auto si = makeSpaceInformation(ctx);
  ompl::geometric::SimpleSetup ss(si);
  ompl::base::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  fromPose({0.5, 0.5, 0.0}, start.get());
  fromPose({2.5, 2.4, 0.0}, goal.get());
  ss.setStartAndGoalStates(start, goal, 0.025);
  ss.setOptimizationObjective(makeObjective(si, ctx, ObjectiveKind::kTerrain));
  ompl::tools::Benchmark bench(ss, "log_test");
  for (const char* name : {"thetastar", "rrtconnect"}) bench.addPlanner(makePlanner(name, si, ctx));
  bench.addExperimentParameter("map", "VARCHAR", "flat");
  bench.setPostRunEvent(
      [](const ompl::base::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
        run["path cost REAL"] = "1.5";
      });
  ompl::tools::Benchmark::Request req(0.5, 1024.0, 2, 0.05, false, /*saveConsoleOutput=*/false,
                                      false);
  bench.benchmark(req);
  const std::string text = benchmarkLogText(bench);
  ASSERT_EQ(text.rfind("OMPL version 1.5.2\n", 0), 0u) << text.substr(0, 40);
  EXPECT_NE(text.find("path cost REAL"), std::string::npos);
  EXPECT_NE(text.find("thetastar"), std::string::npos);

  if (std::system("command -v ompl_benchmark_statistics > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "ompl_benchmark_statistics (package ompl-demos) is not installed";
  const std::string dir = ::testing::TempDir() + "/terranav_log_test";
  std::filesystem::create_directories(dir);
  writeFileAtomically(dir + "/run.log", text);
  std::filesystem::remove(dir + "/run.db");
  const std::string cmd = "ompl_benchmark_statistics " + dir + "/run.log -d " + dir + "/run.db > " +
                          dir + "/out.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readFile(dir + "/out.txt");
  // Count the runs in the database with Python's sqlite3 (the script itself needs Python).
  const std::string count = "python3 -c \"import sqlite3; c = sqlite3.connect('" + dir +
                            "/run.db'); print(c.execute('select count(*) from runs').fetchone()[0],"
                            " c.execute('select version from experiments').fetchone()[0])\" > " +
                            dir + "/count.txt";
  ASSERT_EQ(std::system(count.c_str()), 0);
  EXPECT_EQ(readFile(dir + "/count.txt"), "4 OMPL 1.5.2\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace terranav
