#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace teleopsim::app {

// Writes `content` to `path` through a temporary file in the same directory and a rename, so a
// reader (or an interrupted run) never sees a half-written file. Creates missing parent
// directories. Throws std::runtime_error naming the path on failure.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Creates `dir` and checks a file can be written there; throws with a clear message otherwise.
void RequireWritableDirectory(const std::filesystem::path& dir);

// A file of its own in the temporary directory ($TMPDIR, else /tmp) holding `content`, removed
// with this object: `<stem>-XXXXXX<suffix>`.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& stem, const std::string& suffix, std::string_view content);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace teleopsim::app
