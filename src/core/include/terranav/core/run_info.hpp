#pragma once
// Provenance written next to every result: the full command line, the revision the binary was
// built from, the machine and how many results were read back from an earlier run. No
// timestamps, so the same binary and inputs give the same files.

#include <string>

namespace terranav {

/// `git describe --always` of the source tree the binary was built from, with "-dirty" when a
/// file outside results/ differed from that commit, or "unknown".
std::string buildRevision();

/// buildRevision(), plus "+diff.<hash of git diff HEAD outside results/>" when the tree was
/// dirty: two binaries with the same id were built from the same sources.
std::string buildId();

/// What produced a result file.
struct RunInfo {
  std::string command;       ///< the full command line, arguments joined by spaces
  std::string git_revision;  ///< buildId() of the binary that ran
  std::string machine;       ///< CPU model, core count and OS, one line
  std::string build_flags;   ///< how the binary was compiled
  int resumed = -1;          ///< results read back from an earlier run; < 0: not resumable

  /// Markdown lines "- command: `...`" etc., for the header of a results file.
  std::string markdown() const;
};

/// Collects the run information for the command line `argv`.
RunInfo collectRunInfo(int argc, const char* const* argv, const std::string& build_flags);

/// CPU model, core count and kernel, e.g. "Intel(R) Xeon(R) ... x 2 cores, Linux 6.1".
std::string describeMachine();

}  // namespace terranav
