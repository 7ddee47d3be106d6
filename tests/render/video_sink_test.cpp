// Video sink: frame count and duration of the mp4, clear errors before any frame.
#include "render/video_sink.h"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace teleopsim::render {
namespace {

const std::filesystem::path kDir = std::filesystem::path(TELEOPSIM_RENDER_ARTIFACT_DIR) / "video";
// mp4 timestamps are integer ticks of the stream timebase (15360 Hz for 30 fps)
constexpr double kDurationTolerance = 1e-3;  // s

struct Probe {
  long frames = -1;
  double duration_s = -1.0;
};

// ffprobe's csv line holds the duration (with a decimal point) and the decoded frame count.
Probe FfProbe(const std::filesystem::path& video) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=nb_read_frames,duration -of csv=p=0 '" +
      video.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[256];
  while (pipe != nullptr && std::fgets(buffer, sizeof(buffer), pipe) != nullptr) {
    out += buffer;
  }
  if (pipe != nullptr) {
    pclose(pipe);
  }
  Probe probe;
  std::stringstream fields(out);
  std::string field;
  while (std::getline(fields, field, ',')) {
    if (field.find('.') != std::string::npos) {
      probe.duration_s = std::stod(field);
    } else if (!field.empty() && field != "\n") {
      probe.frames = std::stol(field);
    }
  }
  return probe;
}

Image Frame(int w, int h, int i) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      image.set(x, y,
                {static_cast<std::uint8_t>(x + 8 * i), static_cast<std::uint8_t>(y),
                 static_cast<std::uint8_t>(20 * i), 255});
    }
  }
  return image;
}

TEST(VideoSink, WritesAnMp4WithEveryFrameAtTheFrameRate) {
  const std::filesystem::path path = kDir / "count.mp4";
  std::filesystem::remove(path);
  {
    VideoSink sink(path, 320, 180, 30.0);
    for (int i = 0; i < 15; ++i) {
      sink.Write(Frame(320, 180, i));
    }
    EXPECT_EQ(sink.frames_written(), 15);
    EXPECT_FALSE(std::filesystem::exists(path)) << "only a finished video gets the name";
    sink.Close();
    sink.Close();
  }
  ASSERT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(kDir / "count.tmp.mp4"));
  EXPECT_FALSE(std::filesystem::exists(kDir / "count.tmp.mp4.log"));
  const Probe probe = FfProbe(path);
  EXPECT_EQ(probe.frames, 15);
  EXPECT_NEAR(probe.duration_s, 0.5, kDurationTolerance);
}

TEST(VideoSink, MissingFfmpegFailsClearlyBeforeAnyFrame) {
  const std::filesystem::path empty_dir = kDir / "empty_path";
  std::filesystem::create_directories(empty_dir);
  const std::string saved = std::getenv("PATH") != nullptr ? std::getenv("PATH") : "";
  setenv("PATH", empty_dir.c_str(), 1);
  const std::filesystem::path path = kDir / "missing.mp4";
  std::string message;
  try {
    VideoSink sink(path, 320, 180, 30.0);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_THROW(VideoSink::Check(), std::runtime_error);
  setenv("PATH", saved.c_str(), 1);
  EXPECT_NE(message.find("apt-get install ffmpeg"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(kDir / "missing.tmp.mp4"));
  EXPECT_NO_THROW(VideoSink::Check());
}

TEST(VideoSink, RejectsOddSizesAndWrongFrames) {
  EXPECT_THROW(VideoSink(kDir / "odd.mp4", 321, 180, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoSink(kDir / "odd.mp4", 320, 181, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoSink(kDir / "odd.mp4", 0, 180, 30.0), std::invalid_argument);
  EXPECT_THROW(VideoSink(kDir / "odd.mp4", 320, 180, 0.0), std::invalid_argument);
  VideoSink sink(kDir / "wrong_frame.mp4", 64, 48, 30.0);
  EXPECT_THROW(sink.Write(Frame(64, 50, 0)), std::invalid_argument);
  sink.Write(Frame(64, 48, 0));
  sink.Close();
  EXPECT_THROW(sink.Write(Frame(64, 48, 1)), std::runtime_error);
}

VideoSink* g_interrupted_sink = nullptr;
extern "C" void CloseOnSigint(int) {
  if (g_interrupted_sink != nullptr) {
    g_interrupted_sink->CloseNoThrow();
  }
}

// What a run's SIGINT handler does: close from the handler, and the video stays playable.
TEST(VideoSink, ClosingFromASignalHandlerLeavesAPlayableFile) {
  const std::filesystem::path path = kDir / "interrupted.mp4";
  std::filesystem::remove(path);
  struct sigaction action = {};
  struct sigaction previous = {};
  action.sa_handler = CloseOnSigint;
  sigaction(SIGINT, &action, &previous);
  {
    VideoSink sink(path, 64, 48, 25.0);
    g_interrupted_sink = &sink;
    for (int i = 0; i < 5; ++i) {
      sink.Write(Frame(64, 48, i));
    }
    std::raise(SIGINT);
    g_interrupted_sink = nullptr;
  }
  sigaction(SIGINT, &previous, nullptr);
  const Probe probe = FfProbe(path);
  EXPECT_EQ(probe.frames, 5);
  EXPECT_NEAR(probe.duration_s, 0.2, kDurationTolerance);
}

}  // namespace
}  // namespace teleopsim::render
