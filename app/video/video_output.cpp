#include "app/video/video_output.h"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string_view>
#include <system_error>

#include "app/io/atomic_file.h"
#include "render/png_sink.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

constexpr double kMinRate_fps = 1.0;
constexpr double kMaxRate_fps = 240.0;
// MSAA off: llvmpipe renders 4x MSAA at a quarter of the speed (tools/bench render_bench),
// which would make the encoder wait on the renderer
constexpr int kMsaaSamples = 0;
std::optional<std::pair<int, int>> ParseSize(std::string_view text) {
  const std::size_t x = text.find('x');
  if (x == std::string_view::npos)
    return std::nullopt;
  int w = 0;
  int h = 0;
  const char* end = text.data() + text.size();
  const auto [wp, we] = std::from_chars(text.data(), text.data() + x, w);
  const auto [hp, he] = std::from_chars(text.data() + x + 1, end, h);
  if (we != std::errc() || wp != text.data() + x || he != std::errc() || hp != end)
    return std::nullopt;
  return std::pair{w, h};
}

std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

// `dir` could be made and written: its nearest existing ancestor is a directory that takes a
// file. Probes with a file it removes at once, so nothing is left behind either way.
void RequireCreatable(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec);
  while (!fs::exists(p, ec) && p.has_relative_path()) {
    p = p.parent_path();
  }
  if (!fs::is_directory(p, ec)) {
    throw std::runtime_error(what + " '" + dir.string() + "' is not writable: '" + p.string() +
                             "' is not a directory");
  }
  const fs::path probe = p / (".teleopsim_write_test_" + std::to_string(::getpid()));
  FILE* f = std::fopen(probe.c_str(), "w");
  if (f == nullptr) {
    throw std::runtime_error(what + " '" + dir.string() + "' is not writable (in '" + p.string() +
                             "')");
  }
  std::fclose(f);
  fs::remove(probe, ec);
}

std::vector<double> SortedUnique(std::vector<double> times) {
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

render::RenderConfig ConfigFor(const VideoOptions& options) {
  render::RenderConfig config;
  config.width = options.width;
  config.height = options.height;
  config.msaa_samples = kMsaaSamples;
  config.camera = options.camera;
  return config;
}

}  // namespace

void AddVideoOptions(CLI::App& command, VideoOptions* options) {
  command
      .add_option_function<std::string>(
          "--video", [options](const std::string& file) { options->video = file; },
          "write an H.264 video of the run (default OUT/video.mp4)")
      ->expected(0, 1)
      ->type_name("[FILE.mp4]");
  command.add_flag("--frames", options->frames,
                   "write numbered PNGs to OUT/frames/ with OUT/frames/index.csv (frame,t)");
  command
      .add_option("--snapshot", options->snapshots,
                  "write OUT/snapshot_<t>.png at these simulated times, s")
      ->delimiter(',')
      ->type_name("T[,T...]");
  command.add_option("--fps", options->fps, "frames per simulated second, 1..240 (default 30)");
  command
      .add_option_function<std::string>(
          "--size",
          [options](const std::string& text) {
            std::tie(options->width, options->height) = *ParseSize(text);
          },
          "frame size, even (default 1280x720)")
      ->type_name("WxH")
      ->check(CLI::Validator(
          [](std::string& text) {
            return ParseSize(text) ? std::string() : "expected WxH, e.g. 1280x720, got " + text;
          },
          "WxH"));
  std::vector<std::string> cameras;
  for (const render::CameraMode mode :
       {render::CameraMode::kChase, render::CameraMode::kTop, render::CameraMode::kOverview}) {
    cameras.emplace_back(render::CameraModeName(mode));
  }
  command
      .add_option_function<std::string>(
          "--camera",
          [options](const std::string& name) { options->camera = *render::ParseCameraMode(name); },
          "camera: chase (default), top (follow, north up) or overview (whole track)")
      ->check(CLI::IsMember(cameras));
}

std::optional<fs::path> VideoPath(const VideoOptions& options, const fs::path& out) {
  if (!options.video)
    return std::nullopt;
  return options.video->empty() ? out / "video.mp4" : *options.video;
}

void ValidateVideoOptions(const VideoOptions& options, const fs::path& out, double end_s) {
  if (options.width <= 0 || options.height <= 0 || options.width % 2 != 0 ||
      options.height % 2 != 0) {
    throw std::runtime_error("--size must be even and non-zero (H.264 in yuv420p), got " +
                             std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  if (options.width > render::kMaxImageWidth || options.height > render::kMaxImageHeight) {
    throw std::runtime_error("--size " + std::to_string(options.width) + "x" +
                             std::to_string(options.height) + ": must be at most " +
                             std::to_string(render::kMaxImageWidth) + "x" +
                             std::to_string(render::kMaxImageHeight));
  }
  if (!(options.fps >= kMinRate_fps && options.fps <= kMaxRate_fps)) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", options.fps);
    throw std::runtime_error("--fps must be within 1..240, got " + std::string(text));
  }
  for (const double t : options.snapshots) {
    if (!(t >= 0.0 && t <= end_s)) {
      throw std::runtime_error("--snapshot " + Seconds(t) + " is outside the run (0.." +
                               Seconds(end_s) + " s)");
    }
  }
  if (const std::optional<fs::path> video = VideoPath(options, out)) {
    render::VideoSink::Check();
    std::error_code ec;
    if (fs::is_directory(*video, ec))
      throw std::runtime_error("--video '" + video->string() + "' is a directory");
    RequireCreatable(fs::absolute(*video).parent_path(), "--video directory");
  }
  if (options.frames)
    RequireCreatable(out / "frames", "--frames directory");
  if (!options.snapshots.empty())
    RequireCreatable(out, "--snapshot directory");
}

std::vector<double> SampleTimes(const VideoOptions& options, double end_s) {
  std::vector<double> times;
  for (long k = 0; FrameDue(static_cast<double>(k) / options.fps, end_s); ++k) {
    times.push_back(static_cast<double>(k) / options.fps);
  }
  for (const double t : options.snapshots) {
    if (FrameDue(t, end_s))
      times.push_back(t);
  }
  return SortedUnique(std::move(times));
}

FrameWriter::FrameWriter(const VideoOptions& options, const fs::path& out,
                         const physics::Track& track, const physics::VehicleParams& vehicle,
                         std::string mode_name)
    : options_(options),
      out_(out),
      track_(track),
      vehicle_(vehicle),
      mode_name_(std::move(mode_name)),
      grid_(options.video.has_value() || options.frames),
      snapshots_(SortedUnique(options.snapshots)),
      context_(options.width, options.height),
      renderer_(&context_, ConfigFor(options)) {
  renderer_.SetTrack(BuildTrackScene(track));
  if (const std::optional<fs::path> video = VideoPath(options, out)) {
    video_ =
        std::make_unique<render::VideoSink>(*video, options.width, options.height, options.fps);
  }
  if (options.frames) {
    fs::remove_all(out / "frames");  // no stale frames from a longer earlier run
    fs::create_directories(out / "frames");
    index_csv_ = "frame,t\n";
  }
  stop_signals_.emplace();
}

FrameWriter::~FrameWriter() = default;

FrameHook FrameWriter::Hook() {
  FrameHook hook;
  hook.rate_hz = options_.fps;  // also without grid outputs: the trail needs the samples
  hook.on_frame = [this](const FrameSample& sample) { Consume(sample); };
  hook.extra_times = snapshots_;
  return hook;
}

void FrameWriter::Consume(const FrameSample& sample) {
  if (const int signal_number = StopSignals::Received())
    throw Interrupted(last_t_, signal_number);
  const render::FrameScene scene = BuildFrameScene(sample, vehicle_, mode_name_, track_, &trail_);
  RenderDue(sample, scene);
  last_t_ = sample.t;
}

void FrameWriter::RenderDue(const FrameSample& sample, const render::FrameScene& scene) {
  auto grid_due = [&] {
    return grid_ && FrameDue(static_cast<double>(next_frame_) / options_.fps, sample.t);
  };
  auto snapshot_due = [&] {
    return next_snapshot_ < snapshots_.size() && FrameDue(snapshots_[next_snapshot_], sample.t);
  };
  if (!grid_due() && !snapshot_due())
    return;
  renderer_.Render(scene);
  renderer_.ReadPixels(&image_);
  for (; grid_due(); ++next_frame_) {
    if (video_)
      video_->Write(image_);
    if (options_.frames) {
      char name[32];
      std::snprintf(name, sizeof name, "%06ld.png", next_frame_);
      render::WritePng(out_ / "frames" / name, image_);
      char row[64];
      std::snprintf(row, sizeof row, "%ld,%.6f\n", next_frame_,
                    static_cast<double>(next_frame_) / options_.fps);
      index_csv_ += row;
    }
  }
  for (; snapshot_due(); ++next_snapshot_) {
    const fs::path path = out_ / ("snapshot_" + Seconds(snapshots_[next_snapshot_]) + ".png");
    render::WritePng(path, image_);
    snapshots_written_.push_back(path);
  }
}

void FrameWriter::WriteIndex() const {
  WriteFileAtomic(out_ / "frames" / "index.csv", index_csv_);
}

void FrameWriter::Finish() {
  if (video_)
    video_->Close();
  if (options_.frames)
    WriteIndex();
  stop_signals_.reset();
}

int FrameWriter::Abandon(const Interrupted& stop) noexcept {
  const bool video_ok = video_ == nullptr || video_->CloseNoThrow();
  bool index_ok = true;
  try {
    if (options_.frames)
      WriteIndex();
  } catch (const std::exception&) {
    index_ok = false;
  }
  stop_signals_.reset();
  std::fprintf(stderr, "teleopsim: %s at t = %.3f s (simulated)\n", stop.what(), stop.t_s());
  if (video_) {
    std::fprintf(stderr, "  video %s: %d frames%s\n", Shown(video_->path()).c_str(),
                 video_->frames_written(),
                 video_ok ? ", closed and playable" : ", NOT finished (see ffmpeg's log)");
  }
  if (options_.frames) {
    std::fprintf(stderr, "  frames %s: %ld PNGs%s\n", Shown(out_ / "frames").c_str(), next_frame_,
                 index_ok ? " and index.csv" : ", index.csv not written");
  }
  return StopSignals::ExitCode(stop.signal_number());
}

void FrameWriter::ShowAs(const fs::path& dir) {
  shown_out_ = dir;
}

std::string FrameWriter::Shown(const fs::path& path) const {
  const std::string p = path.string();
  const std::string out = out_.string();
  if (shown_out_.empty() || p.rfind(out, 0) != 0)
    return p;
  return shown_out_.string() + p.substr(out.size());
}

std::vector<std::string> FrameWriter::Report() const {
  std::vector<std::string> lines;
  char size[32];
  std::snprintf(size, sizeof size, "%dx%d, %g fps", options_.width, options_.height, options_.fps);
  const std::string camera(render::CameraModeName(options_.camera));
  if (video_) {
    lines.push_back("wrote video " + Shown(video_->path()) + " (" +
                    std::to_string(video_->frames_written()) + " frames, " + size + ", " + camera +
                    " camera)");
  }
  if (options_.frames) {
    lines.push_back("wrote frames " + Shown(out_ / "frames") + "/ (" + std::to_string(next_frame_) +
                    " PNGs, index.csv)");
  }
  for (const fs::path& p : snapshots_written_) {
    lines.push_back("wrote snapshot " + Shown(p));
  }
  for (std::size_t i = next_snapshot_; i < snapshots_.size(); ++i) {
    lines.push_back("no snapshot at " + Seconds(snapshots_[i]) + " s: the run ended at " +
                    Seconds(last_t_) + " s");
  }
  return lines;
}

}  // namespace teleopsim::app
