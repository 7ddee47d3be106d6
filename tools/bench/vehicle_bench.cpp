// Cost of one 1 ms plant step of the 14-dof car (target <= 5 us: >= 200x real time).
#include <benchmark/benchmark.h>

#include <cmath>

#include "physics/environment.h"
#include "physics/units.h"
#include "physics/vehicle.h"

namespace {

using namespace teleopsim::physics;

// Cornering at 26 km/h with a gently weaving steer, so every force path is active; the car is
// put back every `reset_after` simulated seconds to stay on the track.
void StepCar(benchmark::State& state, const Environment& env, double reset_after) {
  Vehicle car(VehicleParams{}, env, 1e-3);
  car.Reset({.speed = 26.0 / teleopsim::units::kKmhPerMps});
  double t = 0.0;
  for (auto _ : state) {
    car.Step({0.6 * std::sin(t), 0.2});
    t += 1e-3;
    if (t > reset_after) {
      state.PauseTiming();
      car.Reset({.speed = 26.0 / teleopsim::units::kKmhPerMps});
      t = 0.0;
      state.ResumeTiming();
    }
  }
  state.counters["real_time_factor"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * 1e-3, benchmark::Counter::kIsRate);
}

void BM_PlantStepUniform(benchmark::State& state) {
  StepCar(state, Environment(1.0), 60.0);
}
BENCHMARK(BM_PlantStepUniform);

// On the paper track: mu per wheel and the gusts per axle station by hinted projection.
void BM_PlantStepOnTrack(benchmark::State& state) {
  const Track track = Track::Load(std::filesystem::path(TELEOPSIM_ASSET_DIR) / "tracks/paper.toml");
  StepCar(state, Environment(track), 20.0);
}
BENCHMARK(BM_PlantStepOnTrack);

}  // namespace
