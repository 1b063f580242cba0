#pragma once
// Elevation mapping in simulation (`terranav map`). A robot drives the straight line of a task
// (or a given start and goal) over the scenario's terrain and takes depth scans at evenly spaced
// poses with a simulated RGB-D camera; the scans are fused into an elevation map, which is
// compared with the ground truth, printed, and written as a map file, a figure and a Markdown
// summary.

#include <cstdint>
#include <iosfwd>
#include <string>

#include "terranav/core/pose.hpp"
#include "terranav/core/run_info.hpp"

namespace terranav {

/// What to map and where to write it.
struct MappingRunOptions {
  std::string input;         ///< scenario or map file
  std::string authors_data;  ///< the authors' folder for "authors:" references
  bool line_given = false;   ///< start and goal below are used instead of a task
  Pose2 start, goal;
  int task_id = -1;  ///< task whose line is driven; < 0 = the first task
  int scans = 12;
  double camera_height_m = 0.5;
  double camera_pitch_rad = 0.45;
  double motion_sigma_m = 0.002;
  std::uint64_t seed = 1;
  std::string output;         ///< fused map file; empty = none
  std::string png;            ///< figure; empty = none
  std::string summary;        ///< Markdown summary; empty = none
  std::string clouds_dir;     ///< folder for scan_NNN.pcd; empty = none
  std::string mapper_params;  ///< mapper YAML file; empty = defaults
  RunInfo run_info;           ///< provenance for the summary

  /// InputError naming the option for a count, height, pitch or sigma out of range.
  void validate() const;
};

/// Runs the mapping and writes the requested files; one line per scan and the result go to
/// `out`. Throws InputError naming the input and option for an unusable line or file.
void runMapping(const MappingRunOptions& options, std::ostream& out);

}  // namespace terranav
