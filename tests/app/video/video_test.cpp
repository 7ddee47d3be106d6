// End to end: videos, frames and snapshots of `teleopsim run`, the re-render of `teleopsim render`,
// their checks before any work, SIGINT, and the timeseries reader's error messages.
#include <errno.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <string.h>
#include <sys/inotify.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "app/io/timeseries_reader.h"
#include "physics/units.h"
#include "render/png_sink.h"
#include "tests/app/run_cli.h"

extern char** environ;

namespace {

using namespace teleopsim::testing_cli;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";
constexpr double kFps = 10.0;
const std::string kVideoArgs = " --fps 10 --size 320x180";
const std::string kShortRun = "run --mode smith-lookahead --speed 20 --track " + kShort.string();
// a blank frame has one colour; the track, the car and the HUD at 320x180 show over 40
constexpr std::size_t kMinDistinctColors = 10;

struct VideoStream {
  int frames = -1;
  double duration_s = -1.0;
};

// decodes every frame, so a truncated file shows
VideoStream Probe(const fs::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,duration -of default=noprint_wrappers=1 '" +
      video.string() + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  VideoStream s;
  char line[256];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::sscanf(line, "nb_read_frames=%d", &s.frames);
    std::sscanf(line, "duration=%lf", &s.duration_s);
  }
  pclose(pipe);
  return s;
}

std::size_t DistinctColors(const teleopsim::render::Image& image) {
  std::set<std::uint32_t> colors;
  for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    colors.insert(static_cast<std::uint32_t>(image.rgba[i]) << 16 |
                  static_cast<std::uint32_t>(image.rgba[i + 1]) << 8 | image.rgba[i + 2]);
  }
  return colors.size();
}

// One short run with every output, shared by the tests that read it.
class VideoRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // one per process: ctest runs every test of the suite as its own process, in parallel
    dir_ = FreshDir("video_run_" + std::to_string(getpid()));
    run_ = RunTeleopsim(kShortRun + kVideoArgs + " --video --frames --snapshot 1.5 --out " +
                        dir_.string());
    if (run_.exit_code == 0)
      sim_s_ = nlohmann::json::parse(Slurp(dir_ / "timing.json"))["sim_s"].get<double>();
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static fs::path dir_;
  static RunResult run_;
  static double sim_s_;
};

fs::path VideoRun::dir_;
RunResult VideoRun::run_;
double VideoRun::sim_s_ = 0.0;

TEST_F(VideoRun, VideoFramesAndDurationMatchTheSimulatedTime) {
  ASSERT_EQ(run_.exit_code, 0) << run_.output;
  const VideoStream v = Probe(dir_ / "video.mp4");
  EXPECT_NEAR(v.frames, sim_s_ * kFps, 1.0) << run_.output;
  EXPECT_NEAR(v.duration_s, sim_s_, 1.0 / kFps);
  EXPECT_NE(run_.output.find("video " + (dir_ / "video.mp4").string()), std::string::npos)
      << run_.output;
}

TEST_F(VideoRun, FramesAreNumberedPngsAtExactTimes) {
  ASSERT_EQ(run_.exit_code, 0) << run_.output;
  std::ifstream index(dir_ / "frames/index.csv");
  std::string line;
  std::getline(index, line);
  EXPECT_EQ(line, "frame,t");
  int count = 0;
  while (std::getline(index, line)) {
    int k = -1;
    double t = -1.0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d,%lf", &k, &t), 2) << line;
    EXPECT_EQ(k, count);
    EXPECT_NEAR(t, k / kFps, 1e-6) << line;
    char name[32];
    std::snprintf(name, sizeof name, "%06d.png", k);
    EXPECT_TRUE(fs::exists(dir_ / "frames" / name)) << name;
    ++count;
  }
  EXPECT_EQ(count, Probe(dir_ / "video.mp4").frames);
}

TEST_F(VideoRun, SnapshotIsWrittenAndNotBlank) {
  ASSERT_EQ(run_.exit_code, 0) << run_.output;
  const teleopsim::render::Image image = teleopsim::render::ReadPng(dir_ / "snapshot_1.500.png");
  EXPECT_EQ(image.width, 320);
  EXPECT_EQ(image.height, 180);
  EXPECT_GT(DistinctColors(image), kMinDistinctColors);
}

TEST_F(VideoRun, RenderRedrawsTheRunWithTheSameFrameCount) {
  ASSERT_EQ(run_.exit_code, 0) << run_.output;
  const fs::path out = FreshDir("video_rerender");
  const RunResult r =
      RunTeleopsim("render " + dir_.string() + " --video --snapshot 1.5 --camera top" + kVideoArgs +
                   " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Probe(out / "video.mp4").frames, Probe(dir_ / "video.mp4").frames);
  EXPECT_GT(DistinctColors(teleopsim::render::ReadPng(out / "snapshot_1.500.png")),
            kMinDistinctColors);
}

// An altered timeseries (here line 3's x made "abc") is refused by the run's manifest before it
// is parsed; the parser's file:line:column messages are TimeseriesReader's test.
TEST_F(VideoRun, RenderRefusesAnAlteredTimeseries) {
  ASSERT_EQ(run_.exit_code, 0) << run_.output;
  const fs::path copy = FreshDir("video_malformed");
  fs::copy(dir_, copy, fs::copy_options::recursive);
  std::string text = Slurp(copy / "timeseries.csv");
  // line 3's x (the 4th field) becomes "abc"
  std::size_t at = 0;
  for (int newline = 0; newline < 2; ++newline) {
    at = text.find('\n', at) + 1;
  }
  for (int comma = 0; comma < 3; ++comma) {
    at = text.find(',', at) + 1;
  }
  text.replace(at, text.find(',', at) - at, "abc");
  std::ofstream(copy / "timeseries.csv") << text;
  const RunResult r =
      RunTeleopsim("render " + copy.string() + " --video " + (copy / "again.mp4").string());
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("timeseries.csv does not match manifest.json"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(copy / "again.mp4"));
}

TEST(VideoOptions, BadInputFailsBeforeAnyWork) {
  struct Case {
    std::string args;
    int exit_code;
    std::string expected;
  };
  for (const Case& c : std::vector<Case>{
           {"--video --size 321x180", 1, "--size"},
           {"--video --size 0x180", 1, "--size"},
           {"--video --size big", 2, "--size"},
           {"--video --fps 0", 1, "--fps"},
           {"--video --fps 241", 1, "--fps"},
           {"--video --camera nope" + kVideoArgs, 2, "--camera"},
           {"--video /proc/no/such/video.mp4" + kVideoArgs, 1, "not writable"},
           {"--snapshot 400" + kVideoArgs, 1, "--snapshot"},
       }) {
    const fs::path out = FreshDir("video_bad");
    const RunResult r = RunTeleopsim(kShortRun + " " + c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
}

TEST(VideoOptions, MissingFfmpegFailsBeforeAnyWork) {
  const fs::path empty_bin = FreshDir("video_empty_bin");
  fs::create_directories(empty_bin);
  const char* old_path = std::getenv("PATH");
  const std::string path = old_path != nullptr ? old_path : "";
  setenv("PATH", empty_bin.c_str(), 1);  // the shell and the binary are found by absolute path
  const fs::path out = FreshDir("video_no_ffmpeg");
  const RunResult r = RunTeleopsim(kShortRun + kVideoArgs + " --video --out " + out.string());
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("ffmpeg"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

// The staging directory of a run into `out` (run_directory.h), once it exists.
std::optional<fs::path> Staging(const fs::path& out) {
  std::string prefix = out.filename().string();
  prefix.insert(prefix.begin(), '.');  // piecewise: GCC 12's -Wrestrict misfires on a+b+c
  prefix.append(".partial-");
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(out.parent_path(), ec)) {
    if (e.path().filename().string().rfind(prefix, 0) == 0)
      return e.path();
  }
  return std::nullopt;
}

// Waits for the child `pid`, writing a run into `out`, to have sent encoded bytes to the video
// in its staging directory, without polling: inotify reports what is created in out's parent
// (the staging directory appearing) and written in the staging directory (ffmpeg's output), and
// the condition is checked again after each event and after each new watch, so none is missed.
// The child's exit ends the wait at once (a pidfd); `timeout` only bounds a hung child. Returns
// whether the video had bytes.
bool AwaitEncodedBytes(const fs::path& out, pid_t pid, std::chrono::seconds timeout) {
  const int events = inotify_init1(IN_CLOEXEC);
  const int exited = static_cast<int>(syscall(SYS_pidfd_open, pid, 0));
  if (events < 0 || exited < 0) {
    ADD_FAILURE() << "inotify or pidfd: " << strerror(errno);
    return false;
  }
  inotify_add_watch(events, out.parent_path().c_str(), IN_CREATE | IN_MOVED_TO | IN_ONLYDIR);
  bool watching_staging = false;
  bool ready = false;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    const std::optional<fs::path> staging = Staging(out);
    if (staging && !watching_staging) {
      inotify_add_watch(events, staging->c_str(), IN_CREATE | IN_MODIFY | IN_ONLYDIR);
      watching_staging = true;
    }
    std::error_code ec;
    if (staging && fs::file_size(*staging / "video.tmp.mp4", ec) > 0 && !ec) {
      ready = true;
      break;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      break;
    }
    pollfd fds[2] = {{events, POLLIN, 0}, {exited, POLLIN, 0}};
    if (poll(fds, 2, static_cast<int>(left.count())) < 0 && errno != EINTR) {
      break;
    }
    if ((fds[1].revents & POLLIN) != 0) {
      break;  // the child ended before writing any video
    }
    if ((fds[0].revents & POLLIN) != 0) {
      alignas(inotify_event) char buffer[4096];
      [[maybe_unused]] const ssize_t n = read(events, buffer, sizeof buffer);  // drain
    }
  }
  close(exited);
  close(events);
  return ready;
}

// SIGINT, SIGTERM and SIGHUP alike (issue 16, defect 9): the video is closed playable and kept
// in OUT.interrupted, no run directory and no temporary file are left, the exit code says which.
TEST(VideoOptions, AStopSignalClosesThePlayableVideoAndSaysWhereItStopped) {
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    const fs::path out = FreshDir("video_signal");
    fs::path kept = out;
    kept += ".interrupted";
    fs::remove_all(kept);
    const fs::path log = FreshDir("video_signal_log");
    fs::create_directories(log);
    // the paper track: long enough to be interrupted well before its end
    std::vector<std::string> args = {TELEOPSIM_BINARY, "run",   "--mode",    "delay-stanley",
                                     "--video",        "--fps", "10",        "--size",
                                     "320x180",        "--out", out.string()};
    std::vector<char*> argv;
    for (std::string& a : args) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    const std::string log_file = (log / "output.txt").string();
    posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = -1;
    ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    // ffmpeg has written the first encoded bytes of the video: frames have gone through.
    // Measured 0.8-1.3 s on a loaded 2-core machine; the timeout only bounds a hung child.
    if (!AwaitEncodedBytes(out, pid, std::chrono::seconds(120))) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      FAIL() << "no encoded video bytes before the child ended or 120 s passed:\n"
             << Slurp(log_file);
    }
    kill(pid, signal_number);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const std::string output = Slurp(log_file);
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number) << output;
    EXPECT_NE(
        output.find(std::string("interrupted by SIG") + sigabbrev_np(signal_number) + " at t = "),
        std::string::npos)
        << output;
    EXPECT_GT(Probe(kept / "video.mp4").frames, 0) << output;
    EXPECT_FALSE(fs::exists(kept / "video.tmp.mp4")) << output;
    EXPECT_FALSE(fs::exists(out)) << "not a finished run";
    EXPECT_FALSE(Staging(out).has_value()) << "no staging directory left";
    fs::remove_all(kept);
  }
}

TEST(TimeseriesReader, NamesTheLineAndColumnOfAMalformedField) {
  using teleopsim::app::ParseNmpc;
  using teleopsim::app::ParseTimeseries;
  const std::string header =
      "t,s,region,x,y,z,roll,pitch,yaw,v,steer_wheel_deg,road_wheel_deg,cte,heading_err,tau1,"
      "tau2_transit,tau2_age,x_del,y_del,yaw_del,x_pred,y_pred,yaw_pred,x_ref,y_ref,yaw_ref,"
      "wind_mps\n";
  const std::string row =
      "0.010,0.07,A,1.5,2.5,0.5,0,0,0.1,7.2,9.0,0.5,0.1,0,0.06,0.1,0.2,,,,,,,,,,3\n";
  const auto rows = ParseTimeseries(header + row, "ts.csv");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].region, "A");
  EXPECT_DOUBLE_EQ(rows[0].X_WV.x, 1.5);
  EXPECT_NEAR(rows[0].steer_wheel, 9.0 * teleopsim::units::kRadPerDeg, 1e-12);
  EXPECT_FALSE(rows[0].delayed.has_value());
  EXPECT_DOUBLE_EQ(rows[0].wind_across, 3.0);

  auto error = [](auto parse, const std::string& text) {
    try {
      parse(text, "f.csv");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto ts = [](const std::string& t, const std::string& f) { return ParseTimeseries(t, f); };
  EXPECT_EQ(error(ts, header + "0.010,0.07,A,1.x5" + row.substr(16)),
            "f.csv:2:14: column 'x': '1.x5' is not a number");
  EXPECT_EQ(error(ts, header + "0.010,0.07\n"),
            "f.csv:2:1: expected 27 fields like the header, got 2");
  EXPECT_EQ(error(ts, "t,x\n"), "f.csv:1:1: the header has no column 'region'");
  EXPECT_EQ(error(ts, header + row + row), "f.csv:3:1: time 0.010 does not increase");
  EXPECT_EQ(error(ts, header), "f.csv:1:1: no rows after the header");

  const std::string nmpc = "t,status,iters,fallback,solve_ms,road_wheel_cmd,accel_cmd,path\n";
  const auto solves = ParseNmpc(nmpc + "0.020,converged,3,none,1.0,0,0,1:2;3.5:-4\n", "n.csv");
  ASSERT_EQ(solves.size(), 1u);
  ASSERT_EQ(solves[0].path.size(), 2u);
  EXPECT_DOUBLE_EQ(solves[0].path[1].y, -4.0);
  EXPECT_FALSE(solves[0].lateral_capacity.has_value());  // a file from before the column
  const std::string with_grip =
      "t,status,iters,fallback,solve_ms,road_wheel_cmd,accel_cmd,lateral_capacity,path\n";
  const auto grip = ParseNmpc(with_grip + "0.020,capped,1,none,1.0,0,0,2.9500,1:2\n" +
                                  "0.040,capped,1,none,1.0,0,0,inf,1:2\n",
                              "n.csv");
  ASSERT_EQ(grip.size(), 2u);
  EXPECT_DOUBLE_EQ(grip[0].lateral_capacity.value(), 2.95);
  EXPECT_TRUE(std::isinf(grip[1].lateral_capacity.value()));
  const auto np = [](const std::string& t, const std::string& f) { return ParseNmpc(t, f); };
  EXPECT_EQ(error(np, nmpc + "0.020,converged,3,none,1.0,0,0,1:2;3.5-4\n"),
            "f.csv:2:36: column 'path': '3.5-4' is not x:y");
}

}  // namespace
