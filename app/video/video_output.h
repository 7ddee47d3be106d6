#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/io/scene_builder.h"
#include "app/io/stop_signals.h"
#include "app/sim/closed_loop.h"
#include "physics/track.h"
#include "physics/vehicle_params.h"
#include "render/camera.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "render/video_sink.h"

namespace teleopsim::app {

// What `run` and `render` draw of a run, at exact simulated times (docs/design.md section 9).
struct VideoOptions {
  std::optional<std::filesystem::path> video;  // empty path: OUT/video.mp4
  bool frames = false;                         // OUT/frames/NNNNNN.png and OUT/frames/index.csv
  std::vector<double> snapshots;               // OUT/snapshot_<t>.png at these times, s
  double fps = 30.0;                           // 1..240
  int width = 1280;                            // px, even
  int height = 720;                            // px, even
  render::CameraMode camera = render::CameraMode::kChase;

  bool any() const { return video.has_value() || frames || !snapshots.empty(); }
};

// Adds --video [FILE], --frames, --snapshot T[,T...], --fps, --size WxH and --camera. Only the
// syntax is checked while parsing; ValidateVideoOptions checks the values.
void AddVideoOptions(CLI::App& command, VideoOptions* options);

// The video file, if any: a bare --video means out/video.mp4.
std::optional<std::filesystem::path> VideoPath(const VideoOptions& options,
                                               const std::filesystem::path& out);

// Everything that would fail later, checked before any work starts and without writing:
// ffmpeg (for a video), the size (even, non-zero), the fps (1..240), snapshot times within
// [0, end_s] and that the video, frames and snapshots can be written under `out`. Throws
// std::runtime_error with a message for the user.
void ValidateVideoOptions(const VideoOptions& options, const std::filesystem::path& out,
                          double end_s);

// The times at which to sample a recorded run over [0, end_s] for what a live run's
// FrameWriter::Hook() would get: every k / fps and the snapshot times, ascending.
std::vector<double> SampleTimes(const VideoOptions& options, double end_s);

// Renders FrameSamples into the outputs of VideoOptions. Grid frames (video, --frames) are due
// at k / fps and snapshots at their own times (FrameDue: the first sample at or past each); a
// sample is rendered once whatever it serves, and every sample feeds the trail and the HUD's
// strip plot. While it lives, a stop signal (SIGINT, SIGTERM, SIGHUP) only sets a flag: the next
// Consume throws Interrupted, and Abandon() leaves a playable video. Not thread-safe (one GL
// context).
class FrameWriter {
 public:
  // Starts ffmpeg for a video. `options` must have passed ValidateVideoOptions.
  FrameWriter(const VideoOptions& options, const std::filesystem::path& out,
              const physics::Track& track, const physics::VehicleParams& vehicle,
              std::string mode_name);
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  // The hook for RunClosedLoop: at the fps, plus every snapshot time.
  FrameHook Hook();
  // One sample, times ascending. Throws Interrupted after a stop signal.
  void Consume(const FrameSample& sample);
  // Finishes the video and frames/index.csv and restores the signals; throws when ffmpeg failed.
  void Finish();
  // After Interrupted: keeps what was written (the video closed playable, the index of the
  // frames so far), restores the signals and says on stderr where it stopped. Returns the exit
  // code, 128 + the signal.
  int Abandon(const Interrupted& stop) noexcept;
  // Messages name the files written under `out` as under `dir`, where they will be once a
  // staging directory has been swapped in (run_directory.h).
  void ShowAs(const std::filesystem::path& dir);
  // One line per output ("wrote ...", or a snapshot the run ended before), for the report.
  std::vector<std::string> Report() const;

 private:
  std::string Shown(const std::filesystem::path& path) const;
  void RenderDue(const FrameSample& sample, const render::FrameScene& scene);
  void WriteIndex() const;

  VideoOptions options_;
  std::filesystem::path out_;
  const physics::Track& track_;
  const physics::VehicleParams& vehicle_;
  std::string mode_name_;
  bool grid_;                      // video or frames: every k / fps is rendered
  std::vector<double> snapshots_;  // ascending, unique
  render::OsMesaContext context_;
  render::Renderer renderer_;
  std::unique_ptr<render::VideoSink> video_;
  render::Image image_;
  TrailState trail_;
  long next_frame_ = 0;
  std::size_t next_snapshot_ = 0;
  double last_t_ = 0.0;
  std::string index_csv_;
  std::vector<std::filesystem::path> snapshots_written_;
  std::optional<StopSignals> stop_signals_;  // while frames are written
  std::filesystem::path shown_out_;          // ShowAs; empty: out_ itself
};

}  // namespace teleopsim::app
