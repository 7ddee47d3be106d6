#pragma once
// The scratch directory of this test process: made with mkdtemp, so two processes (two checkouts,
// the release and asan suites, ctest -j) never share one; removed when the process exits.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>

namespace teleopsim::testing_files {

class ProcessScratch {
 public:
  ProcessScratch() {
    std::string name =
        (std::filesystem::path(testing::TempDir()) / "teleopsim-test-XXXXXX").string();
    if (mkdtemp(name.data()) == nullptr)
      throw std::runtime_error("cannot make a scratch directory from " + name);
    path_ = name;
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

inline const std::filesystem::path& ScratchDir() {
  static const ProcessScratch scratch;
  return scratch.path();
}

}  // namespace teleopsim::testing_files
