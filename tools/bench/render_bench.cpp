// Frames per second of the headless renderer at 1280x720 on the paper track: render only,
// render + readback, render + H.264 encode, and the cost of one PNG snapshot.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "physics/track.h"
#include "physics/units.h"
#include "render/osmesa_context.h"
#include "render/png_sink.h"
#include "render/renderer.h"
#include "render/video_sink.h"

namespace {

using namespace teleopsim;
using render::CameraMode;

constexpr int kWidth = 1280;
constexpr int kHeight = 720;
constexpr double kFps = 30.0;
constexpr double kCarS_m = 120.0;  // where the car is on the paper track (arc length)

const physics::Track& PaperTrack() {
  static const physics::Track track =
      physics::Track::Load(std::filesystem::path(TELEOPSIM_ASSET_DIR) / "tracks/paper.toml");
  return track;
}

render::Point2 At(const physics::Track& track, double s, double lateral_m) {
  const physics::CenterlinePoint c = track.At(s);
  return {c.p_W.x() - lateral_m * std::sin(c.heading), c.p_W.y() + lateral_m * std::cos(c.heading)};
}

render::Pose2 PoseAt(const physics::Track& track, double s, double lateral_m) {
  const render::Point2 p = At(track, s, lateral_m);
  return {p.x, p.y, track.At(s).heading};
}

// What app/ builds from a run: the same conversion, kept minimal.
render::TrackScene PaperScene() {
  const physics::Track& track = PaperTrack();
  const double half = track.def().width_m / 2.0;
  render::TrackScene scene;
  for (const physics::CenterlinePoint& c : track.samples()) {
    scene.centerline.push_back(At(track, c.s, 0.0));
    scene.left_edge.push_back(At(track, c.s, half));
    scene.right_edge.push_back(At(track, c.s, -half));
    scene.mu.push_back(track.MuAt(c.s));
  }
  for (const physics::TrackRegion& r : track.regions()) {
    scene.regions.push_back({r.name, At(track, (r.s_start + r.s_end) / 2.0, half + 4.0)});
  }
  for (const physics::TrackCone& c : track.cones()) {
    scene.cones.push_back({c.p_W.x(), c.p_W.y()});
  }
  for (const physics::TrackGust& g : track.gusts()) {
    const render::Point2 p = At(track, g.center_s, 0.0);
    scene.gusts.push_back({p, {g.direction_W.x(), g.direction_W.y()}});
  }
  return scene;
}

render::FrameScene PaperFrame() {
  const physics::Track& track = PaperTrack();
  render::FrameScene f;
  f.t = 20.0;
  f.car = PoseAt(track, kCarS_m, 0.4);
  f.road_wheel_angle_rad = 0.1;
  f.delayed_pose = PoseAt(track, kCarS_m - 1.5, 0.3);
  f.predicted_pose = PoseAt(track, kCarS_m + 0.2, 0.5);
  f.reference_pose = PoseAt(track, kCarS_m + 4.0, 0.1);
  for (double ds = 0.0; ds <= 10.0; ds += 0.2) {
    f.nmpc_path.push_back(At(track, kCarS_m + ds, 0.4 - 0.03 * ds));
  }
  for (double s = 0.0; s <= kCarS_m; s += 0.1) {
    f.trail.push_back(At(track, s, 0.4 * std::sin(0.1 * s)));
  }
  const Eigen::Vector2d wind = track.WindAt(kCarS_m);
  f.wind.push_back({At(track, kCarS_m, 3.0), {wind.x(), wind.y()}});
  f.hud.mode = "delay-srpt";
  f.hud.v_ref_mps = 26.0 / units::kKmhPerMps;
  f.hud.speed_mps = 7.1;
  f.hud.region.push_back('C');  // not = "C": GCC 12 -O3 reports a false -Wrestrict
  for (int i = 0; i < 300; ++i) {
    f.hud.cte_history_m.push_back(static_cast<float>(0.5 * std::sin(0.05 * i)));
  }
  f.hud.cte_history_span_s = 10.0;
  return f;
}

render::OsMesaContext& Context() {
  static render::OsMesaContext context(kWidth, kHeight);
  return context;
}

render::RenderConfig Config(int msaa_samples) {
  render::RenderConfig config;
  config.width = kWidth;
  config.height = kHeight;
  config.msaa_samples = msaa_samples;
  return config;
}

void SetFps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Args: camera (0 chase, 1 top, 2 overview), MSAA samples. glFinish makes the frame's work count.
void BM_Render(benchmark::State& state) {
  render::Renderer renderer(&Context(), Config(static_cast<int>(state.range(1))));
  renderer.SetTrack(PaperScene());
  const render::FrameScene frame = PaperFrame();
  const auto camera = static_cast<CameraMode>(state.range(0));
  for (auto _ : state) {
    renderer.Render(frame, camera);
    Context().SwapBuffers();
  }
  SetFps(state);
}
BENCHMARK(BM_Render)->Args({0, 0})->Args({1, 0})->Args({2, 0})->Args({0, 4})->UseRealTime();

void BM_RenderReadback(benchmark::State& state) {
  render::Renderer renderer(&Context(), Config(0));
  renderer.SetTrack(PaperScene());
  const render::FrameScene frame = PaperFrame();
  render::Image image;
  for (auto _ : state) {
    renderer.Render(frame, CameraMode::kChase);
    renderer.ReadPixels(&image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  SetFps(state);
}
BENCHMARK(BM_RenderReadback)->UseRealTime();

// ffmpeg encodes in its own process in parallel; the rate is what the pipe sustains.
void BM_RenderEncode(benchmark::State& state) {
  render::Renderer renderer(&Context(), Config(0));
  renderer.SetTrack(PaperScene());
  render::FrameScene frame = PaperFrame();
  const std::filesystem::path video =
      std::filesystem::temp_directory_path() /
      ("teleopsim_render_bench_" + std::to_string(::getpid()) + ".mp4");
  render::VideoSink sink(video, kWidth, kHeight, kFps);
  render::Image image;
  for (auto _ : state) {
    frame.t += 1.0 / kFps;
    renderer.Render(frame, CameraMode::kChase);
    renderer.ReadPixels(&image);
    sink.Write(image);
  }
  SetFps(state);
  sink.Close();
  std::filesystem::remove(video);
}
BENCHMARK(BM_RenderEncode)->UseRealTime()->Unit(benchmark::kMillisecond);

void BM_PngSnapshot(benchmark::State& state) {
  render::Renderer renderer(&Context(), Config(0));
  renderer.SetTrack(PaperScene());
  renderer.Render(PaperFrame(), CameraMode::kChase);
  const render::Image image = renderer.ReadPixels();
  const std::filesystem::path png =
      std::filesystem::temp_directory_path() /
      ("teleopsim_render_bench_" + std::to_string(::getpid()) + ".png");
  for (auto _ : state) {
    render::WritePng(png, image);
  }
  std::filesystem::remove(png);
}
BENCHMARK(BM_PngSnapshot)->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
