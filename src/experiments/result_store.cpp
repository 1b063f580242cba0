#include "terranav/experiments/result_store.hpp"

#include <filesystem>
#include <iomanip>
#include <sstream>
#include <system_error>

#include "terranav/core/atomic_file.hpp"
#include "terranav/core/error.hpp"
#include "terranav/core/run_info.hpp"
#include "terranav/core/text_hash.hpp"

namespace terranav {

namespace fs = std::filesystem;

namespace {

constexpr const char* kJobLine = "# job ";
constexpr const char* kFingerprintLine = "# fingerprint ";

// The rest of `line` after `prefix`, or nullopt when it does not start with it.
std::optional<std::string> after(const std::string& line, const std::string& prefix) {
  if (line.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  return line.substr(prefix.size());
}

}  // namespace

std::string contentHash(const std::string& content) {
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << hashText(content);
  return hex.str();
}

Fingerprint::Fingerprint() : Fingerprint(buildId()) {}

Fingerprint::Fingerprint(const std::string& build_id) { add("build", build_id); }

Fingerprint& Fingerprint::addFile(const std::string& role, const std::string& path) {
  return add(role, path + " " + contentHash(readFile(path)));
}

Fingerprint& Fingerprint::add(const std::string& name, const std::string& value) {
  text_ += name + " " + value + "\n";
  return *this;
}

std::string Fingerprint::fullHex() const { return contentHash(text_); }

std::string Fingerprint::shortHex() const { return fullHex().substr(0, 8); }

ResultStore::ResultStore(std::string dir, std::string extension)
    : dir_(std::move(dir)), extension_(std::move(extension)) {}

std::string ResultStore::path(const std::string& job_key, const Fingerprint& fingerprint) const {
  return dir_ + "/" + job_key + "_" + fingerprint.shortHex() + extension_;
}

std::string ResultStore::runningMarker(const std::string& job_key) const {
  return dir_ + "/" + job_key + ".running";
}

std::optional<std::string> ResultStore::load(const std::string& job_key,
                                             const Fingerprint& fingerprint) const {
  const std::string file = path(job_key, fingerprint);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::istringstream in(readFile(file));
  std::string job_line, fingerprint_line;
  if (!std::getline(in, job_line) || !std::getline(in, fingerprint_line)) return std::nullopt;
  // A file copied or renamed under another job's name is not that job's result.
  if (after(job_line, kJobLine) != job_key) return std::nullopt;
  if (after(fingerprint_line, kFingerprintLine) != fingerprint.fullHex()) return std::nullopt;
  const auto offset = static_cast<std::size_t>(in.tellg());
  return in.str().substr(offset);
}

void ResultStore::save(const std::string& job_key, const Fingerprint& fingerprint,
                       const std::string& payload) const {
  forget(job_key);
  writeFileAtomically(path(job_key, fingerprint), kJobLine + job_key + "\n" + kFingerprintLine +
                                                      fingerprint.fullHex() + "\n" + payload);
}

void ResultStore::forget(const std::string& job_key) const {
  // <job key>_<8 hex><extension>: the exact length keeps job "a" off job "a_b"'s files.
  const std::string prefix = job_key + "_";
  const std::size_t length = prefix.size() + 8 + extension_.size();
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() == length && name.compare(0, prefix.size(), prefix) == 0 &&
        name.compare(name.size() - extension_.size(), extension_.size(), extension_) == 0)
      fs::remove(entry.path(), ec);
  }
}

int ResultStore::removeStaleMarkers() const {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir_, ec))
    if (entry.path().extension() == ".running" && fs::remove(entry.path(), ec)) ++removed;
  return removed;
}

}  // namespace terranav
