// A downstream program: builds a tilted plane and checks a height lookup through the installed
// terranav::terrain target. Exit code 0 only if the answer is right.
#include <cmath>
#include <cstdio>

#include "terranav/terrain/elevation_map.hpp"

int main() {
  terranav::GridGeometry geometry;
  geometry.resolution = 0.1;
  geometry.size_x = 10;
  geometry.size_y = 10;
  terranav::ElevationMap map(geometry);
  for (int ix = 0; ix < geometry.size_x; ++ix)
    for (int iy = 0; iy < geometry.size_y; ++iy)
      map.at(ix, iy) = static_cast<float>(0.5 * geometry.cellCenter({ix, iy}).x());
  const auto height = map.heightAt({0.42, 0.3});
  if (!height || std::abs(*height - 0.21) > 1e-5) {
    std::fprintf(stderr, "wrong height lookup\n");
    return 1;
  }
  std::printf("terranav consumer: height %.3f m\n", *height);
  return 0;
}
