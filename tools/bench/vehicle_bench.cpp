// Cost of one 1 ms plant step of the 14-dof car (target <= 5 us: >= 200x real time).
#include <benchmark/benchmark.h>

#include <cmath>

#include "physics/environment.h"
#include "physics/vehicle.h"

namespace {

using namespace teleopsim::physics;

// Cornering at 26 km/h with a gently weaving steer: every force path is active.
void BM_PlantStepUniform(benchmark::State& state) {
  const Environment env(1.0);
  Vehicle car(VehicleParams{}, env, 1e-3);
  car.Reset({.speed = 26.0 / 3.6});
  double t = 0.0;
  for (auto _ : state) {
    car.Step({0.6 * std::sin(t), 0.2});
    t += 1e-3;
    if (t > 60.0) {
      state.PauseTiming();
      car.Reset({.speed = 26.0 / 3.6});
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepUniform);

// The same on the paper track: mu per wheel and the gusts by hinted projection.
void BM_PlantStepOnTrack(benchmark::State& state) {
  const Track track = Track::Load(std::filesystem::path(TELEOPSIM_ASSET_DIR) / "tracks/paper.toml");
  const Environment env(track);
  Vehicle car(VehicleParams{}, env, 1e-3);
  car.Reset({.speed = 26.0 / 3.6});
  double t = 0.0;
  for (auto _ : state) {
    car.Step({0.6 * std::sin(t), 0.2});
    t += 1e-3;
    if (t > 20.0) {
      state.PauseTiming();
      car.Reset({.speed = 26.0 / 3.6});
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlantStepOnTrack);

}  // namespace
