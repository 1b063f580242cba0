// terranav sim with --path on the paper's world: the files it writes, the 3D trajectory with
// velocities, and a figure that holds the top view and, under it, the side view of pitch and
// roll against time.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "terranav/experiments/sim_run.hpp"
#include "terranav/viz/figure.hpp"

namespace terranav {
namespace {

namespace fs = std::filesystem;

TEST(SimRun, APathOnThePlatformWritesTrajectoryEventsAndBothViews) {
  const fs::path dir =
      fs::temp_directory_path() / ("terranav_sim_run_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    std::ofstream(dir / "path.csv") << "x,y\n-1.2,1.5\n0.0,1.5\n";  // across the ledge
  }
  for (const char* plant : {"bullet", "kinematic"}) {
    SimRunOptions o;
    o.input = std::string(TERRANAV_SOURCE_DIR) + "/scenarios/sim_world.yaml";
    o.source_dir = TERRANAV_SOURCE_DIR;
    o.path_file = (dir / "path.csv").string();
    o.plant = plant;
    o.output_dir = (dir / plant).string();
    std::ostringstream out;
    runSim(o, out);
    EXPECT_NE(out.str().find("reached the end"), std::string::npos) << out.str();
    for (const char* f : {"trajectory.csv", "trajectory_2d.csv", "events.txt", "sim.png"})
      EXPECT_TRUE(fs::exists(dir / plant / f)) << plant << " " << f;
    const viz::RasterImage png = viz::readPng((dir / plant / "sim.png").string());
    // The top view of the 8 m x 8 m world is about 900 x 900 px; the side view adds 300 px.
    EXPECT_EQ(png.width, 900);
    EXPECT_GT(png.height, 800) << plant;
  }
  std::ifstream csv(dir / "bullet" / "trajectory.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "t_s,x,y,z,roll,pitch,yaw,vx,vy,vz");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace terranav
