// Linked into every test program: the process works in a temp folder of its own
// (TMPDIR=<system temp>/terranav-test-<pid>, which std::filesystem::temp_directory_path and
// mktemp read), so two suites running at once (release and sanitize) cannot delete each other's
// files under fixed names. The folder is removed when the process exits.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace {

class PrivateTempDir {
 public:
  PrivateTempDir() {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::temp_directory_path(ec);
    if (ec) return;
    dir_ = base / ("terranav-test-" + std::to_string(pid_));
    if (!std::filesystem::create_directories(dir_, ec) || ec) {
      dir_.clear();
      return;
    }
    ::setenv("TMPDIR", dir_.c_str(), 1);
  }
  ~PrivateTempDir() {
    // Only the process that made it: a forked child that exits normally must not remove it.
    std::error_code ec;
    if (!dir_.empty() && ::getpid() == pid_) std::filesystem::remove_all(dir_, ec);
  }
  PrivateTempDir(const PrivateTempDir&) = delete;
  PrivateTempDir& operator=(const PrivateTempDir&) = delete;

 private:
  pid_t pid_ = ::getpid();
  std::filesystem::path dir_;
};

const PrivateTempDir kPrivateTempDir;

}  // namespace
