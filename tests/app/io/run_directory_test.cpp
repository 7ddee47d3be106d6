// A run directory is complete or absent (issue 16, defect 3): written into a staging sibling,
// swapped in whole, checked by its manifest.
#include "app/io/run_directory.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "app/io/atomic_file.h"
#include "tests/app/run_cli.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using testing_cli::FreshDir;
using testing_cli::RunTeleopsim;
using testing_cli::Slurp;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";

void WriteRun(const fs::path& dir, const std::string& summary, bool with_extra) {
  RunDirectoryWriter writer(dir);
  WriteFileAtomic(writer.staging() / "summary.json", summary);
  if (with_extra)
    WriteFileAtomic(writer.staging() / "nmpc.csv", "t\n");
  writer.Commit("id-" + summary);
}

std::string VerifyError(const fs::path& dir) {
  try {
    VerifyRunDirectory(dir);
  } catch (const IncompleteRun& e) {
    return e.what();
  }
  return "";
}

TEST(RunDirectory, ARerunReplacesTheWholeDirectory) {
  const fs::path dir = FreshDir("rundir_rerun");
  WriteRun(dir, "{\"a\": 1}\n", true);
  EXPECT_EQ(VerifyRunDirectory(dir).experiment, "id-{\"a\": 1}\n");
  WriteRun(dir, "{\"b\": 2}\n", false);
  const RunManifest m = VerifyRunDirectory(dir);
  EXPECT_EQ(m.experiment, "id-{\"b\": 2}\n");
  ASSERT_EQ(m.files.size(), 1u);
  EXPECT_EQ(m.files[0].path, "summary.json");
  EXPECT_FALSE(fs::exists(dir / "nmpc.csv")) << "a stale file of the previous run";
  for (const fs::directory_entry& e : fs::directory_iterator(dir.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find(".cli_rundir_rerun.partial-"), std::string::npos)
        << e.path();
  }
}

TEST(RunDirectory, AnUnrelatedDirectoryIsNotReplaced) {
  const fs::path dir = FreshDir("rundir_unrelated");
  fs::create_directories(dir);
  std::ofstream(dir / "thesis.tex") << "years of work\n";
  EXPECT_THROW(RunDirectoryWriter{dir}, std::runtime_error);
  EXPECT_EQ(Slurp(dir / "thesis.tex"), "years of work\n");
}

TEST(RunDirectory, AnUncommittedRunLeavesNothing) {
  const fs::path dir = FreshDir("rundir_uncommitted");
  fs::path staging;
  {
    RunDirectoryWriter writer(dir);
    staging = writer.staging();
    WriteFileAtomic(staging / "summary.json", "{}\n");
  }
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(dir));
}

TEST(RunDirectory, StagingLeftByAKilledProcessIsRemoved) {
  const fs::path dir = FreshDir("rundir_killed");
  // the pid of a process that has exited and been reaped
  const pid_t child = fork();
  if (child == 0)
    _exit(0);
  waitpid(child, nullptr, 0);
  const std::string prefix = "." + dir.filename().string() + ".partial-";
  const fs::path left = dir.parent_path() / (prefix + std::to_string(child) + "-abcdef");
  fs::create_directories(left);
  const fs::path alive = dir.parent_path() / (prefix + std::to_string(getpid()) + "-ghijkl");
  fs::create_directories(alive);
  WriteRun(dir, "{}\n", false);
  EXPECT_FALSE(fs::exists(left));
  EXPECT_TRUE(fs::exists(alive)) << "a live process's staging is its own";
  fs::remove_all(alive);
}

TEST(RunDirectory, AReaderRefusesWhatDoesNotMatchTheManifest) {
  const fs::path dir = FreshDir("rundir_verify");
  fs::create_directories(dir);
  EXPECT_NE(VerifyError(dir).find("manifest.json is missing"), std::string::npos);
  WriteRun(dir, "{\"a\": 1}\n", true);
  EXPECT_EQ(VerifyError(dir), "");
  std::ofstream(dir / "nmpc.csv", std::ios::app) << "1\n";
  EXPECT_NE(VerifyError(dir).find("nmpc.csv does not match manifest.json"), std::string::npos);
  fs::remove(dir / "nmpc.csv");
  EXPECT_NE(VerifyError(dir).find("nmpc.csv does not match manifest.json"), std::string::npos);
  // a manifest naming a file outside its directory
  WriteFileAtomic(dir / "manifest.json",
                  R"({"teleopsim": "x", "experiment": "e", "files": [{"path": "../x", )"
                  R"("bytes": 0, "sha256": ""}]})");
  EXPECT_NE(VerifyError(dir).find("outside the directory"), std::string::npos);
  WriteFileAtomic(dir / "manifest.json", "{\"teleopsim\": ");
  EXPECT_NE(VerifyError(dir).find("malformed manifest"), std::string::npos);
}

TEST(RunDirectory, ARerunOfAnotherModeLeavesNoFileOfTheFirst) {
  const fs::path out = FreshDir("rundir_cli");
  const std::string common =
      " --speed 18 --track " + kShort.string() + " --set run.max_time_s=2 --out " + out.string();
  ASSERT_EQ(RunTeleopsim("run --mode nodelay-srpt" + common).exit_code, 0);
  ASSERT_TRUE(fs::exists(out / "nmpc.csv"));
  const testing_cli::RunResult r = RunTeleopsim("run --mode nodelay-stanley" + common);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "nmpc.csv"));
  EXPECT_EQ(VerifyError(out), "");
  // a video asked inside the run directory is part of it, in its manifest
  const testing_cli::RunResult video =
      RunTeleopsim("run --mode nodelay-stanley --video " + (out / "clip.mp4").string() +
                   " --fps 5 --size 160x90" + common);
  ASSERT_EQ(video.exit_code, 0) << video.output;
  EXPECT_NE(video.output.find("wrote video " + (out / "clip.mp4").string()), std::string::npos)
      << video.output;
  EXPECT_GT(fs::file_size(out / "clip.mp4"), 0u);
  EXPECT_NE(Slurp(out / "manifest.json").find("\"clip.mp4\""), std::string::npos);
  EXPECT_EQ(VerifyError(out), "");
  // --out on a directory that is not a run's is refused and left alone
  const fs::path mine = FreshDir("rundir_cli_mine");
  fs::create_directories(mine);
  std::ofstream(mine / "notes.txt") << "mine\n";
  const testing_cli::RunResult refused =
      RunTeleopsim("run --mode nodelay-stanley --speed 18 --out " + mine.string());
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(refused.output.find("is not a run directory"), std::string::npos) << refused.output;
  EXPECT_EQ(Slurp(mine / "notes.txt"), "mine\n");
}

}  // namespace
}  // namespace teleopsim::app
