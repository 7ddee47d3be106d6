// A sweep's results can be trusted across reruns (issue 16): a resumed cell is the same
// experiment or is not reused, keys the grid owns cannot be overridden, a failed or interrupted
// sweep writes no summary, and a sweep killed at any point resumes to the same bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <chrono>
#include <thread>

#include "tests/app/run_cli.h"

extern char** environ;

namespace {

using namespace teleopsim::testing_cli;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";
const std::string kCells =
    "sweep --modes nodelay-lookahead,delay-stanley --speeds 18,22 "
    "--set track.file=" +
    kShort.string();
const std::string kGrid = kCells + " --jobs 2";
// the files of a cell that depend only on its inputs and seed
constexpr const char* kDeterministic[] = {"summary.json", "regions.csv", "timeseries.csv",
                                          "config.resolved.toml"};

int CompleteCells(const fs::path& sweep) {
  int n = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(sweep / "runs", ec))
    n += fs::exists(e.path() / "manifest.json") ? 1 : 0;
  return n;
}

// Processes whose command line names `dir`: the workers of a sweep into it.
int ProcessesNaming(const fs::path& dir) {
  int n = 0;
  for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
    const std::string cmdline = Slurp(e.path() / "cmdline");
    n += cmdline.find(dir.string() + "/runs/") != std::string::npos ? 1 : 0;
  }
  return n;
}

pid_t Start(const std::string& args, const fs::path& log) {
  std::vector<std::string> storage = {
      "/bin/sh", "-c",
      "exec " + std::string(TELEOPSIM_BINARY) + " " + args + " > " + log.string() + " 2>&1"};
  std::vector<char*> argv;
  for (std::string& a : storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, "/bin/sh", nullptr, nullptr, argv.data(), environ), 0);
  return pid;
}

// Waits (polling, 20 ms) for `done` or 120 s.
template <class Predicate>
bool Await(Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

TEST(SweepResume, AChangedSettingIsNotResumedFromTheOldCells) {
  const fs::path out = FreshDir("resume_changed");
  ASSERT_EQ(RunTeleopsim(kGrid + " --out " + out.string()).exit_code, 0);
  const std::string before = Slurp(out / "summary.csv");
  const std::string scaled = kGrid + " --set delay.downlink.scale=2 --out " + out.string();
  RunResult r = RunTeleopsim(scaled);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("other settings"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--force"), std::string::npos) << r.output;
  EXPECT_EQ(Slurp(out / "summary.csv"), before) << "a refused sweep changes nothing";
  // --force recomputes the cells: the delayed mode's results change, the no-delay one's do not
  r = RunTeleopsim(scaled + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 recomputed"), std::string::npos) << r.output;
  const std::string after = Slurp(out / "summary.csv");
  EXPECT_NE(after, before);
  // the same as a fresh sweep with that setting
  const fs::path fresh = FreshDir("resume_changed_fresh");
  ASSERT_EQ(RunTeleopsim(kGrid + " --set delay.downlink.scale=2 --out " + fresh.string()).exit_code,
            0);
  EXPECT_EQ(Slurp(fresh / "summary.csv"), after);
  // a changed input file is another experiment too, whatever its path
  const fs::path track = out / "short_copy.toml";
  fs::copy_file(kShort, track);
  r = RunTeleopsim(
      "sweep --modes nodelay-lookahead,delay-stanley --speeds 18,22 --jobs 2 "
      "--set delay.downlink.scale=2 --set track.file=" +
      track.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << "the same content elsewhere is the same experiment\n" << r.output;
  EXPECT_NE(r.output.find("4 done before"), std::string::npos) << r.output;
  std::ofstream(track, std::ios::app) << "# changed\n";
  r = RunTeleopsim(
      "sweep --modes nodelay-lookahead,delay-stanley --speeds 18,22 --jobs 2 "
      "--set delay.downlink.scale=2 --set track.file=" +
      track.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
}

TEST(SweepResume, ASmallerGridIsRefusedUnlessForced) {
  const fs::path out = FreshDir("resume_smaller");
  ASSERT_EQ(RunTeleopsim(kGrid + " --out " + out.string()).exit_code, 0);
  const std::string smaller =
      "sweep --modes nodelay-lookahead --speeds 18,22 --jobs 2 "
      "--set track.file=" +
      kShort.string() + " --out " + out.string();
  RunResult r = RunTeleopsim(smaller);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("outside this grid"), std::string::npos) << r.output;
  r = RunTeleopsim(smaller + " --force");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(out / "runs/delay-stanley_18kmh_seed1"));
  const std::string csv = Slurp(out / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4) << csv;
}

TEST(SweepResume, KeysTheGridOwnsAreRefusedInSet) {
  for (const std::string& set :
       {std::string("run.speed_kmh=14"), std::string("run.mode=delay-srpt"),
        std::string("run.seed=3"), std::string(" run.seed = 3")}) {
    const fs::path out = FreshDir("resume_grid_key");
    const RunResult r = RunTeleopsim(kGrid + " --set '" + set + "' --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << set << "\n" << r.output;
    EXPECT_NE(r.output.find("use --"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out)) << set;
  }
  const fs::path out = FreshDir("resume_grid_key");
  const RunResult r =
      RunTeleopsim(kGrid + " --delay-scale 2 --set delay.uplink.scale=3 --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("use --delay-scale"), std::string::npos) << r.output;
}

TEST(SweepResume, AFailedRunLeavesNoSummaryAndSaysHowMany) {
  const fs::path out = FreshDir("resume_failed");
  // something that is not a run directory where a cell goes: its run refuses to replace it
  fs::create_directories(out / "runs/delay-stanley_22kmh_seed1");
  std::ofstream(out / "runs/delay-stanley_22kmh_seed1/notes.txt") << "mine\n";
  const RunResult r = RunTeleopsim(kGrid + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("1 of 4 run(s) failed"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  EXPECT_EQ(Slurp(out / "runs/delay-stanley_22kmh_seed1/notes.txt"), "mine\n");
  EXPECT_NE(Slurp(out / "logs/delay-stanley_22kmh_seed1.log").find("not a run directory"),
            std::string::npos);
}

// Killed with SIGKILL after k cells (k = 0, 1, 3), then resumed: the same bytes as a sweep that
// was never interrupted; the workers die with the sweep.
TEST(SweepResume, KilledAtAnyPointAndResumedGivesTheSameBytes) {
  const fs::path reference = FreshDir("resume_reference");
  ASSERT_EQ(RunTeleopsim(kGrid + " --out " + reference.string()).exit_code, 0);
  for (const int after_cells : {0, 1, 3}) {
    const fs::path out = FreshDir("resume_killed");
    const fs::path log = FreshDir("resume_killed.log");
    const pid_t pid = Start(kGrid + " --out " + out.string(), log);
    ASSERT_TRUE(Await([&] { return CompleteCells(out) >= after_cells; })) << after_cells;
    if (after_cells == 0) {
      ASSERT_TRUE(Await([&] { return ProcessesNaming(out) > 0; })) << "a worker started";
    }
    kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    EXPECT_TRUE(Await([&] { return ProcessesNaming(out) == 0; })) << "workers outlived the sweep";
    const RunResult r = RunTeleopsim(kGrid + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << after_cells << "\n" << r.output;
    EXPECT_EQ(Slurp(out / "summary.csv"), Slurp(reference / "summary.csv")) << after_cells;
    for (const fs::directory_entry& cell : fs::directory_iterator(reference / "runs")) {
      for (const char* file : kDeterministic) {
        const fs::path name = cell.path().filename() / file;
        EXPECT_EQ(Slurp(out / "runs" / name), Slurp(reference / "runs" / name))
            << after_cells << " " << name;
      }
    }
    for (const fs::directory_entry& e : fs::directory_iterator(out / "runs"))
      EXPECT_NE(e.path().filename().string().front(), '.') << "staging left: " << e.path();
  }
}

TEST(SweepResume, SigtermStopsTheWorkersAndTheSameCommandResumes) {
  const fs::path out = FreshDir("resume_sigterm");
  const fs::path log = FreshDir("resume_sigterm.log");
  const pid_t pid = Start(kCells + " --jobs 1 --out " + out.string(), log);
  ASSERT_TRUE(Await([&] { return CompleteCells(out) >= 1; }));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  const std::string output = Slurp(log);
  ASSERT_TRUE(WIFEXITED(status)) << output;
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM) << output;
  EXPECT_NE(output.find("interrupted by SIGTERM"), std::string::npos) << output;
  EXPECT_FALSE(fs::exists(out / "summary.csv"));
  EXPECT_EQ(ProcessesNaming(out), 0);
  const RunResult r = RunTeleopsim(kGrid + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "summary.csv"));
}

}  // namespace
