// Cost of the track queries the closed loop makes every plant step (one per axle station).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "physics/track.h"

namespace {

using teleopsim::physics::Track;

const Track& PaperTrack() {
  static const Track track =
      Track::Load(std::filesystem::path(TELEOPSIM_ASSET_DIR) / "tracks/paper.toml");
  return track;
}

// Points 1.2 m left of the centreline, 0.3 m apart, queried in order with the previous answer as
// the hint: a harder walk than the loop's (at 26 km/h a car moves 7 mm per 1 ms step).
void BM_ProjectNear(benchmark::State& state) {
  const Track& track = PaperTrack();
  std::vector<Eigen::Vector2d> points;
  for (double s = 0.0; s < track.length(); s += 0.3) {
    const auto c = track.At(s);
    points.push_back(c.p_W + 1.2 * Eigen::Vector2d(-std::sin(c.heading), std::cos(c.heading)));
  }
  std::size_t i = 0;
  double hint = 0.0;
  for (auto _ : state) {
    const auto proj = track.ProjectNear(points[i], 0.0, hint);
    benchmark::DoNotOptimize(proj);
    hint = proj.s;
    if (++i == points.size()) {
      i = 0;
      hint = 0.0;
    }
  }
}
BENCHMARK(BM_ProjectNear);

// Global search from random points within 5 m of the track.
void BM_ProjectGlobal(benchmark::State& state) {
  const Track& track = PaperTrack();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> s(0.0, track.length()), d(-5.0, 5.0);
  std::vector<Eigen::Vector2d> points;
  for (int k = 0; k < 4096; ++k) {
    const auto c = track.At(s(rng));
    points.push_back(c.p_W + d(rng) * Eigen::Vector2d(-std::sin(c.heading), std::cos(c.heading)));
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(track.Project(points[i], 0.0));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_ProjectGlobal);

void BM_CenterlineAt(benchmark::State& state) {
  const Track& track = PaperTrack();
  double s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(track.At(s));
    s += 0.37;
    if (s > track.length())
      s = 0.0;
  }
}
BENCHMARK(BM_CenterlineAt);

}  // namespace
