#pragma once
// Results are written atomically: a temporary file beside the target, then a rename, so an
// interrupted run never leaves a half-written file.

#include <string>
#include <utility>
#include <vector>

namespace terranav {

/// Writes `content` to `path` through a temporary file and rename; creates parent folders.
/// Throws InputError naming the path when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& content);

/// Files that belong together (a PNG and its sidecar, an export folder): every file is written
/// to a temporary name first, and only when all are written are they renamed into place, so a
/// failure leaves none of them new (and none half-written).
class AtomicFileSet {
 public:
  /// Queues `content` for `path` (nothing is written yet).
  void add(std::string path, std::string content);
  /// Writes every queued file to a temporary name, then renames them all; on a failure removes
  /// the temporaries and throws InputError naming the file that failed.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> files_;
};

/// Reads a whole file; throws InputError naming the path when it cannot be read.
std::string readFile(const std::string& path);

}  // namespace terranav
