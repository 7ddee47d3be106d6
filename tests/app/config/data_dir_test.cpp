#include "app/config/data_dir.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "app/io/version.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Sets TELEOPSIM_DATA_DIR for one test and restores it after.
class DataDirTest : public testing_files::TempDirTest {
 protected:
  void SetUp() override {
    TempDirTest::SetUp();
    if (const char* old = std::getenv("TELEOPSIM_DATA_DIR"))
      saved_ = old;
  }
  void TearDown() override {
    if (saved_)
      setenv("TELEOPSIM_DATA_DIR", saved_->c_str(), 1);
    else
      unsetenv("TELEOPSIM_DATA_DIR");
    TempDirTest::TearDown();
  }
  std::optional<std::string> saved_;
};

TEST_F(DataDirTest, BuildTreeHasTheInstalledLayoutLinkedToTheSources) {
  unsetenv("TELEOPSIM_DATA_DIR");
  // the test binary sits in build/bin like teleopsim: bin/../share/teleopsim
  EXPECT_EQ(fs::canonical(DataDir()),
            fs::canonical(fs::read_symlink("/proc/self/exe").parent_path() / "../share/teleopsim"));
  EXPECT_EQ(AssetDir(), fs::canonical(TELEOPSIM_ASSET_DIR));
  EXPECT_EQ(ReportScript(), fs::canonical(fs::path(TELEOPSIM_ASSET_DIR) / "../tools/report.py"));
  EXPECT_TRUE(fs::is_regular_file(AssetDir() / "tracks/paper.toml"));
}

TEST_F(DataDirTest, EnvironmentPointsElsewhere) {
  fs::create_directories(dir_ / "share/assets/tracks");
  WriteFile("share/report.py", "");
  setenv("TELEOPSIM_DATA_DIR", (dir_ / "share").c_str(), 1);
  EXPECT_EQ(AssetDir(), fs::canonical(dir_ / "share/assets"));
  EXPECT_EQ(ReportScript(), fs::canonical(dir_ / "share/report.py"));
}

TEST_F(DataDirTest, ADirectoryWithoutAssetsIsRefusedByName) {
  setenv("TELEOPSIM_DATA_DIR", dir_.c_str(), 1);
  try {
    DataDir();
    FAIL() << "a data directory without assets/ was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("TELEOPSIM_DATA_DIR='" + dir_.string() + "'"));
    EXPECT_THAT(e.what(), HasSubstr("no assets/"));
  }
}

TEST(VersionTest, ProjectVersionAndRevisionAreBakedIn) {
  EXPECT_EQ(Version(), TELEOPSIM_PROJECT_VERSION);
  EXPECT_FALSE(Revision().empty());
}

}  // namespace
}  // namespace teleopsim::app
