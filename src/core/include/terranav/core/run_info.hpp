#pragma once
// Provenance written next to every result: the command that made it, the git revision of the
// source tree and the machine. No timestamps, so the same binary and inputs give the same files.

#include <string>

namespace terranav {

/// What produced a result file.
struct RunInfo {
  std::string command;       ///< the command line, arguments joined by spaces
  std::string git_revision;  ///< `git describe --always --dirty` of the source tree, or "unknown"
  std::string machine;       ///< CPU model, core count and OS, one line
  std::string build_flags;   ///< how the binary was compiled

  /// Markdown lines "- command: `...`" etc., for the header of a results file.
  std::string markdown() const;
};

/// Collects the run information; `source_dir` is the repository to ask git about.
RunInfo collectRunInfo(int argc, const char* const* argv, const std::string& source_dir,
                       const std::string& build_flags);

/// CPU model, core count and kernel, e.g. "Intel(R) Xeon(R) ... x 2 cores, Linux 6.1".
std::string describeMachine();

}  // namespace terranav
