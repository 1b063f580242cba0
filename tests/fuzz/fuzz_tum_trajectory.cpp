// The TUM trajectory reader of `terranav fuse --poses` (timestamp tx ty tz qx qy qz qw).
#include <cmath>

#include "fuzz_support.hpp"
#include "terranav/mapping/trajectory_io.hpp"

using namespace terranav;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeInput("trajectory.txt", data, size);
  fuzz::expectInputErrorOr([&] {
    for (const StampedPose& p : loadTumTrajectory(path)) {
      if (!std::isfinite(p.t) || !p.pose.matrix().allFinite()) __builtin_trap();
    }
  });
  return 0;
}
