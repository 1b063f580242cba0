#pragma once
// One resumable-run store for every experiment. A finished job (a Table 1 task, an OMPL
// benchmark experiment) is saved under its job key in <dir>/<job key>_<fingerprint><ext>; the
// file records the job key and the full fingerprint, and is reused only when both match the
// request. The fingerprint covers the build id of the binary, the content of every input file
// (maps, tasks, presets, scenarios) and the experiment's options, so a rebuilt binary or an
// edited input recomputes instead of reusing.

#include <optional>
#include <string>

namespace terranav {

/// What a stored result depends on: build id, input file contents and named option values.
class Fingerprint {
 public:
  /// A fingerprint that starts with the build id of this binary (buildId()).
  Fingerprint();
  /// A fingerprint that starts with `build_id` (tests of the invalidation rule).
  explicit Fingerprint(const std::string& build_id);

  /// Adds the content hash of an input file; throws InputError naming the file when unreadable.
  Fingerprint& addFile(const std::string& role, const std::string& path);
  /// Adds a named value (an option, a map size, a preset's resolved text).
  Fingerprint& add(const std::string& name, const std::string& value);

  /// Every part, one "name value" line each (hashes for files).
  const std::string& text() const { return text_; }
  /// 16 hex digits over text(), recorded in the result file.
  std::string fullHex() const;
  /// The first 8 of fullHex(), part of the file name.
  std::string shortHex() const;

 private:
  std::string text_;
};

/// 16 hex digits of hashText(content): the hash a fingerprint records for a file or a blob.
std::string contentHash(const std::string& content);

/// A folder of stored results of one experiment.
class ResultStore {
 public:
  /// Results live in `dir` (created on first save) as <job key>_<fingerprint><extension>.
  ResultStore(std::string dir, std::string extension);

  /// The payload stored for `job_key` when the file's recorded job key and fingerprint equal the
  /// requested ones; nullopt when missing, malformed or recorded for another job or fingerprint.
  std::optional<std::string> load(const std::string& job_key, const Fingerprint& fingerprint) const;
  /// Writes the payload atomically and removes the job's files with other fingerprints.
  void save(const std::string& job_key, const Fingerprint& fingerprint,
            const std::string& payload) const;
  /// Removes every stored file of the job, whatever its fingerprint.
  void forget(const std::string& job_key) const;
  /// The file of the job's result under this fingerprint.
  std::string path(const std::string& job_key, const Fingerprint& fingerprint) const;

  /// The marker file of a job in progress (<dir>/<job key>.running).
  std::string runningMarker(const std::string& job_key) const;
  /// Removes the markers a killed earlier run left behind; returns how many.
  int removeStaleMarkers() const;

  /// The folder of the store.
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  std::string extension_;
};

}  // namespace terranav
