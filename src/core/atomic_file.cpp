#include "terranav/core/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "terranav/core/error.hpp"

namespace terranav {

namespace {

std::filesystem::path temporaryName(const std::filesystem::path& target) {
  return target.string() + ".tmp." + std::to_string(::getpid());
}

// Writes content to tmp; false (tmp removed) on failure.
bool writeTemporary(const std::filesystem::path& tmp, const std::string& content) {
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (out) out.write(content.data(), static_cast<std::streamsize>(content.size()));
    if (out && out.flush()) return true;
  }
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  return false;
}

}  // namespace

void writeFileAtomically(const std::string& path, const std::string& content) {
  AtomicFileSet files;
  files.add(path, content);
  files.commit();
}

void AtomicFileSet::add(std::string path, std::string content) {
  files_.emplace_back(std::move(path), std::move(content));
}

void AtomicFileSet::commit() {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::vector<fs::path> written;
  const auto removeWritten = [&] {
    for (const fs::path& tmp : written) fs::remove(tmp, ec);
  };
  for (const auto& [path, content] : files_) {
    const fs::path target(path);
    if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
    const fs::path tmp = temporaryName(target);
    if (fs::is_directory(target, ec) || !writeTemporary(tmp, content)) {
      removeWritten();
      throwInputError(path, "", "cannot write file");
    }
    written.push_back(tmp);
  }
  for (std::size_t i = 0; i < files_.size(); ++i) {
    fs::rename(written[i], files_[i].first, ec);
    if (ec) {
      for (std::size_t k = i; k < written.size(); ++k) fs::remove(written[k], ec);
      throwInputError(files_[i].first, "", "cannot move the finished file into place");
    }
  }
  files_.clear();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throwInputError(path, "", "cannot open file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

}  // namespace terranav
