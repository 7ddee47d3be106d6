#pragma once

#include <sys/types.h>

#include <atomic>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace teleopsim::render {

struct VideoConfig {
  std::string ffmpeg = "ffmpeg";    // executable, looked up on PATH
  std::string preset = "veryfast";  // x264 preset; veryfast or faster keeps up with rendering
  int crf = 20;                     // x264 constant quality, lower is better (18-28 typ)
};

// Streams RGBA frames to an ffmpeg child (H.264, yuv420p, mp4), the shape of MuJoCo's
// sample/record.cc. ffmpeg writes <stem>.tmp<ext> next to the output, renamed to the output on
// a successful close, so a finished name is always a finished video. ffmpeg runs in its own
// process group: a terminal's Ctrl-C reaches only us, and closing finalises the file.
class VideoSink {
 public:
  // Throws std::runtime_error naming the package to install when `ffmpeg -version` cannot run.
  static void Check(const std::string& ffmpeg = "ffmpeg");

  // Checks ffmpeg first, so a missing one fails before any frame is rendered. Throws
  // std::invalid_argument for an odd or non-positive size (yuv420p needs even ones) or a
  // non-positive fps, std::runtime_error when ffmpeg is missing or does not start.
  VideoSink(const std::filesystem::path& path, int width, int height, double fps,
            const VideoConfig& config = {});
  ~VideoSink();  // CloseNoThrow()
  VideoSink(const VideoSink&) = delete;
  VideoSink& operator=(const VideoSink&) = delete;

  // Appends one frame (row 0 at the top, the sink's size). Throws std::invalid_argument for a
  // wrong size and std::runtime_error (with ffmpeg's log) when ffmpeg has stopped.
  void Write(const Image& frame);

  // Ends the stream, waits for ffmpeg and renames the file; throws std::runtime_error with
  // ffmpeg's log when it failed. Idempotent.
  void Close();
  // Close without exceptions or allocation, only async-signal-safe calls, so a SIGINT handler
  // may call it and leave a playable file. Returns whether the video is complete.
  bool CloseNoThrow() noexcept;

  int frames_written() const { return frames_; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::string ErrorWithLog(const std::string& what) const;

  std::filesystem::path path_;
  std::string tmp_path_;  // C strings prepared up front for the signal-safe close
  std::string final_path_;
  std::string log_path_;
  int width_ = 0;
  int height_ = 0;
  int frames_ = 0;
  int fd_ = -1;  // write end of ffmpeg's stdin
  pid_t pid_ = -1;
  std::atomic<bool> closed_{false};
  std::atomic<bool> ok_{false};
};

}  // namespace teleopsim::render
