// The NMPC's cost on a real lap: the inputs of every solve of a delay-srpt run at 26 km/h on the
// paper track (recorded once, at start-up), replayed into a fresh controller in order, so the
// warm starts see the lap's own sequence. Also the capped solutions' distance from fully
// converged ones on the same inputs. Wall-clock figures only.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/closed_loop.h"
#include "app/config_keys.h"
#include "app/run_keys.h"
#include "app/vehicle_keys.h"
#include "control/nmpc.h"

namespace {

using namespace teleopsim;

const control::NmpcInputLog& RecordedLap() {
  static const control::NmpcInputLog log = [] {
    const app::Config config = app::ResolveWithVehicle(app::BuildSchema(), std::nullopt,
                                                       {"run.mode=delay-srpt", "run.speed_kmh=26"});
    const physics::VehicleParams vehicle = app::VehicleParamsFrom(config);
    const physics::Track track = physics::Track::Load(config.GetPath("track.file"));
    control::NmpcInputLog recorded;
    app::RunSettings settings = app::RunSettingsFrom(config);
    settings.nmpc_input_log = &recorded;
    app::RunClosedLoop(track, vehicle, settings, false);
    return recorded;
  }();
  return log;
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void BM_NmpcReplayLap(benchmark::State& state) {
  const control::NmpcInputLog& lap = RecordedLap();
  std::vector<double> ms;
  int converged = 0, capped = 0, failed = 0;
  for (auto _ : state) {
    control::Nmpc nmpc(lap.params);
    for (const auto& [measurement, reference] : lap.inputs) {
      const control::NmpcOutput out = nmpc.Solve(measurement, reference);
      ms.push_back(out.solve_ms);
      converged += out.status == control::NmpcStatus::kConverged;
      capped += out.status == control::NmpcStatus::kCapped;
      failed += out.status == control::NmpcStatus::kFailed;
    }
  }
  const double n = static_cast<double>(ms.size());
  state.counters["solves"] = static_cast<double>(lap.inputs.size());
  state.counters["median_ms"] = Quantile(ms, 0.5);
  state.counters["p90_ms"] = Quantile(ms, 0.9);
  state.counters["p99_ms"] = Quantile(ms, 0.99);
  state.counters["max_ms"] = Quantile(ms, 1.0);
  state.counters["converged_or_capped_pct"] = 100.0 * (converged + capped) / n;
  state.counters["failed"] = failed;
}
BENCHMARK(BM_NmpcReplayLap)->Iterations(1)->Unit(benchmark::kSecond);

// The experiments' capped plans against plans converged from the same warm start: the same
// inputs go to two controllers, one with the cap, one allowed to converge.
void BM_NmpcReplayCappedVsConverged(benchmark::State& state) {
  const control::NmpcInputLog& lap = RecordedLap();
  control::NmpcParams converged_params = lap.params;
  converged_params.max_iterations = 50;
  std::vector<double> distance;
  for (auto _ : state) {
    control::Nmpc capped(lap.params);
    control::Nmpc converged(converged_params);
    for (const auto& [measurement, reference] : lap.inputs) {
      const control::NmpcOutput a = capped.Solve(measurement, reference);
      const control::NmpcOutput b = converged.Solve(measurement, reference);
      double worst = 0.0;
      for (std::size_t i = 0; i < std::min(a.path.size(), b.path.size()); ++i) {
        worst = std::max(worst, std::hypot(a.path[i].x - b.path[i].x, a.path[i].y - b.path[i].y));
      }
      distance.push_back(worst);
    }
  }
  state.counters["path_diff_median_m"] = Quantile(distance, 0.5);
  state.counters["path_diff_p99_m"] = Quantile(distance, 0.99);
  state.counters["path_diff_max_m"] = Quantile(distance, 1.0);
  state.counters["within_5cm_pct"] =
      100.0 *
      static_cast<double>(
          std::count_if(distance.begin(), distance.end(), [](double d) { return d <= 0.05; })) /
      static_cast<double>(distance.size());
}
BENCHMARK(BM_NmpcReplayCappedVsConverged)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
