#pragma once
// A run directory is complete or absent (docs/design.md section 8.4). Its files are written into
// a fresh sibling, `manifest.json` last (every file's size and SHA-256, and the experiment id),
// and the sibling is then swapped in for the directory in one rename, so a reader sees the old
// complete run or the new one, never a mix. Readers call VerifyRunDirectory and refuse a
// directory whose manifest is missing or does not match its files.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace teleopsim::app {

// Thrown for a directory that is not a complete run directory; the message names it and why.
class IncompleteRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ManifestEntry {
  std::string path;  // relative to the run directory, '/'-separated
  std::uintmax_t bytes = 0;
  std::string sha256;
};

struct RunManifest {
  std::string experiment;  // ExperimentId of the run's configuration
  std::string version;     // teleopsim version and revision that wrote it
  std::vector<ManifestEntry> files;
};

// Writes one run directory. The staging sibling `.NAME.partial-PID-XXXXXX` exists from
// construction; it is removed unless committed (an exception, a refused run) or kept as
// `NAME.interrupted`.
class RunDirectoryWriter {
 public:
  // Refuses (std::runtime_error) a `dir` that exists and is neither empty nor a run directory,
  // so a mistyped --out cannot replace unrelated files. Removes the staging siblings that
  // processes no longer alive left behind (a SIGKILL), then creates its own.
  explicit RunDirectoryWriter(std::filesystem::path dir);
  ~RunDirectoryWriter();
  RunDirectoryWriter(const RunDirectoryWriter&) = delete;
  RunDirectoryWriter& operator=(const RunDirectoryWriter&) = delete;

  // Where the run's files go until Commit.
  const std::filesystem::path& staging() const { return staging_; }
  const std::filesystem::path& dir() const { return dir_; }

  // Writes manifest.json over every file in staging and swaps staging in for dir; the previous
  // directory, if any, is removed.
  void Commit(const std::string& experiment);
  // An interrupted run: staging, with what it holds (a playable video), becomes
  // interrupted_dir(), NAME.interrupted (replacing an older one), which no reader accepts.
  void KeepAsInterrupted();
  std::filesystem::path interrupted_dir() const;

 private:
  std::filesystem::path dir_;
  std::filesystem::path staging_;
  bool done_ = false;
};

// Removes the staging directories in `parent` that processes no longer alive left behind.
void RemoveAbandonedStagingIn(const std::filesystem::path& parent);

// True for a directory a RunDirectoryWriter may replace: empty, or holding what a run writes.
bool MayReplaceAsRunDirectory(const std::filesystem::path& dir);

// The manifest of a complete run directory, every listed file checked against its size and
// digest; throws IncompleteRun otherwise.
RunManifest VerifyRunDirectory(const std::filesystem::path& dir);

}  // namespace teleopsim::app
