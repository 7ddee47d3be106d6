#pragma once
// Scratch directories of one process: made with mkdtemp under $TMPDIR (or /tmp), so two
// processes (two checkouts, the release and asan suites, ctest -j, two fuzzers) never share one;
// removed when the process exits normally.

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace teleopsim::testing_files {

class ProcessScratch {
 public:
  // `prefix`: the directory's name before mkdtemp's six random characters
  explicit ProcessScratch(const std::string& prefix) {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = (tmp != nullptr && *tmp != '\0' ? std::string(tmp) : std::string("/tmp"));
    pattern += "/" + prefix + "-XXXXXX";
    // a harness failure, not an error of the code under test
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::logic_error("cannot make a scratch directory from " + pattern);
    path_ = pattern;
  }
  ~ProcessScratch() {
    std::error_code ignored;  // a test's leftovers must not fail the process at exit
    std::filesystem::remove_all(path_, ignored);
  }
  ProcessScratch(const ProcessScratch&) = delete;
  ProcessScratch& operator=(const ProcessScratch&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The test process's scratch directory.
inline const std::filesystem::path& ScratchDir() {
  static const ProcessScratch scratch("teleopsim-test");
  return scratch.path();
}

}  // namespace teleopsim::testing_files
