#pragma once
// The paper's Table 2 experiment (`terranav bench table2`): the closed loop (navigation_loop.hpp)
// on scenarios/sim_world.yaml along its ten-segment route, with MPPI-SR and MPPI-ST (the paper's
// settings: presets table2_sr and table2_st) and the DWA baseline on the map binarised by
// Slope-Traversability, each with the paper's reference (the straight line to the next
// waypoint) and with a global path (Theta* on the live map), over several seeds.
//
// Per run: route completed, waypoints reached, path length, travel time, mean control step
// time, and the events the paper reports: tipped, stuck or blocked, a brick touched, the pit
// entered, the ledge crossed, the steep ramp entered. Each of the paper's qualitative outcomes
// is printed as reproduced (in every seed), partly (in some) or not, with the paper's numbers
// beside ours (26.2 / 25.9 m, 114 / 119 s, 21 / 90 ms). Every run is kept in the result store
// <output>/.runs/ (keyed by method, reference, plant and seed; fingerprint over the build, the
// scenario, the presets and the options), so an interrupted run resumes.
//
// Writes <output>/table2.md (outcomes and numbers with 95 % intervals), runs.csv (every run),
// table2_route.png and table2_global.png (the route dashed and the first seed's trajectory of
// each method over the map, as the paper's Fig. 4) and README.md (command, revision, machine,
// how to reproduce).

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "terranav/core/run_info.hpp"

namespace terranav {

/// What to run and where to write it.
struct Table2Options {
  std::string source_dir;  ///< repository root: scenarios/ and scenarios/controllers/
  std::string output_dir = "results/table2";
  std::vector<std::string> methods;     ///< table2MethodIds(); empty = all
  std::vector<std::string> references;  ///< "route" and/or "global"; empty = both
  int seeds = 5;
  std::uint64_t seed = 1;           ///< base seed; run k uses deriveSeed(seed, k)
  std::string plant = "kinematic";  ///< kinematic or bullet
  double time_limit_s = 400.0;      ///< simulated seconds per run
  /// How long each command takes to reach the plant (NavigationOptions::command_delay_s):
  /// "none", "paper" (each MPPI method's step time in the paper, 21 and 90 ms; DWA, whose step
  /// time the paper does not give, none) or seconds in [0, 0.1) for every method.
  std::string command_delay = "none";
  bool resume = true;
  RunInfo run_info;

  /// InputError naming the option for an unknown method or reference, or a bad count.
  void validate() const;
};

/// Method ids: mppi_sr, mppi_st, dwa.
std::vector<std::string> table2MethodIds();

/// The command delay a method runs with under Table2Options::command_delay, in seconds.
double table2CommandDelay(const Table2Options& options, const std::string& method);

/// What the run did.
struct Table2Summary {
  int runs = 0;
  int computed = 0;
  int resumed = 0;
  std::string markdown;  ///< the text of table2.md
};

/// Runs (or resumes) the experiment and writes the files; one progress line per run.
Table2Summary runTable2(const Table2Options& options, std::ostream& progress);

}  // namespace terranav
