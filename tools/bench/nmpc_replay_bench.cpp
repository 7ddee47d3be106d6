// The NMPC's cost on a real lap: the inputs of every solve of a delay-srpt run at 26 km/h on the
// paper track (recorded once, at start-up), replayed into a fresh controller in order, so the
// warm starts see the lap's own sequence. Also each capped solution's distance from the fully
// converged solution of the same problem from the same warm start.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/sim/closed_loop.h"
#include "control/nmpc.h"

namespace {

using namespace teleopsim;

// The lap's configuration: the experiments' defaults, then TELEOPSIM_BENCH_SET's key=value
// overrides (';'-separated, e.g. "nmpc.max_iterations=3;nmpc.step_tol=0.02") to measure
// another budget with the same benchmark.
std::vector<std::string> LapOverrides() {
  std::vector<std::string> sets = {"run.mode=delay-srpt", "run.speed_kmh=26"};
  const char* env = std::getenv("TELEOPSIM_BENCH_SET");
  for (std::string_view rest = env != nullptr ? env : ""; !rest.empty();) {
    const std::size_t end = std::min(rest.find(';'), rest.size());
    if (end > 0)
      sets.emplace_back(rest.substr(0, end));
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return sets;
}

// Every solve's inputs and the track region the car was in.
struct Lap {
  control::NmpcInputLog log;
  std::vector<std::string> region;  // per solve
};

const Lap& RecordedLap() {
  static const Lap lap = [] {
    const app::Config config =
        app::ResolveWithVehicle(app::BuildSchema(), std::nullopt, LapOverrides());
    const physics::VehicleParams vehicle = app::VehicleParamsFrom(config);
    const physics::Track track = physics::Track::Load(config.GetPath("track.file"));
    Lap recorded;
    app::RunClosedLoop(track, vehicle, app::RunSettingsFrom(config), false, {}, {},
                       {.nmpc_inputs = &recorded.log});
    double s = 0.0;
    for (const auto& [measurement, reference] : recorded.log.inputs) {
      s = track.ProjectNear({measurement.X_WV.x, measurement.X_WV.y}, measurement.X_WV.yaw, s).s;
      recorded.region.push_back(track.regions()[static_cast<std::size_t>(track.RegionAt(s))].name);
    }
    return recorded;
  }();
  return lap;
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

void BM_NmpcReplayLap(benchmark::State& state) {
  const control::NmpcInputLog& lap = RecordedLap().log;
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

// A placement (run start, reset after leaving the track) shows as a jump of the measured pose:
// a 20 ms interval at 26 km/h moves 0.14 m.
constexpr double kPlacementJump_m = 1.0;
constexpr std::size_t kAfterPlacementSolves = 50;  // 1 s
// The lap's hardest probes (region G's slide) take up to 144 iterations; at 100 some stopped.
constexpr int kProbeMaxIterations = 1000;
constexpr double kPathTol_m = 0.05;  // the accuracy target's

struct PathDiffs {
  std::vector<double> m;  // a failed capped solve counts as infinitely far
  void Report(benchmark::State& state, const std::string& prefix) const {
    state.counters[prefix + "_n"] = static_cast<double>(m.size());
    if (m.empty()) {
      return;
    }
    state.counters[prefix + "_within_5cm_pct"] =
        100.0 *
        static_cast<double>(
            std::count_if(m.begin(), m.end(), [](double d) { return d <= kPathTol_m; })) /
        static_cast<double>(m.size());
    state.counters[prefix + "_median_m"] = Quantile(m, 0.5);
    state.counters[prefix + "_p99_m"] = Quantile(m, 0.99);
    state.counters[prefix + "_max_m"] = Quantile(m, 1.0);
  }
};

// Each capped plan against the converged solution of its own problem: before every solve the
// controller is probed (Nmpc::ProbeConverged, from the warm start that solve uses), then solves
// capped; the distance is the largest over the horizon's nodes. At a placement the controller
// is reset, as SrptController is in the run, so no warm start spans the jump. Splits: solves
// within 1 s of a placement or not, and whether the probe itself converged.
void BM_NmpcReplayCappedVsConverged(benchmark::State& state) {
  const control::NmpcInputLog& lap = RecordedLap().log;
  const std::vector<std::string>& region = RecordedLap().region;
  PathDiffs all, after_placement, steady, probe_converged, probe_not_converged;
  std::map<std::string, PathDiffs> per_region;
  // the iterations the converged probe and the budgeted solve took where they are > 5 cm apart
  std::vector<double> miss_probe_iterations, miss_capped_iterations;
  int probe_failed = 0;
  int placements = 0;
  for (auto _ : state) {
    control::Nmpc nmpc(lap.params);
    std::size_t since_placement = 0;
    for (std::size_t i = 0; i < lap.inputs.size(); ++i) {
      const auto& [measurement, reference] = lap.inputs[i];
      if (i == 0 ||
          std::hypot(measurement.X_WV.x - lap.inputs[i - 1].first.X_WV.x,
                     measurement.X_WV.y - lap.inputs[i - 1].first.X_WV.y) > kPlacementJump_m) {
        nmpc.Reset();
        since_placement = 0;
        ++placements;
      }
      const control::NmpcOutput probe =
          nmpc.ProbeConverged(measurement, reference, kProbeMaxIterations);
      const control::NmpcOutput capped = nmpc.Solve(measurement, reference);
      const bool placed = since_placement++ < kAfterPlacementSolves;
      if (probe.status == control::NmpcStatus::kFailed) {
        ++probe_failed;
        continue;
      }
      double worst = capped.status == control::NmpcStatus::kFailed
                         ? std::numeric_limits<double>::infinity()
                         : 0.0;
      for (std::size_t k = 0; k < std::min(capped.path.size(), probe.path.size()); ++k) {
        worst = std::max(worst, std::hypot(capped.path[k].x - probe.path[k].x,
                                           capped.path[k].y - probe.path[k].y));
      }
      all.m.push_back(worst);
      per_region[region[i]].m.push_back(worst);
      if (worst > kPathTol_m) {
        miss_probe_iterations.push_back(probe.iterations);
        miss_capped_iterations.push_back(capped.iterations);
      }
      (placed ? after_placement : steady).m.push_back(worst);
      (probe.status == control::NmpcStatus::kConverged ? probe_converged : probe_not_converged)
          .m.push_back(worst);
    }
  }
  state.counters["placements"] = placements;
  state.counters["probe_failed"] = probe_failed;
  all.Report(state, "all");
  after_placement.Report(state, "placed1s");
  steady.Report(state, "steady");
  probe_converged.Report(state, "probe_conv");
  probe_not_converged.Report(state, "probe_notconv");
  if (!miss_probe_iterations.empty()) {
    state.counters["miss_probe_iters_median"] = Quantile(miss_probe_iterations, 0.5);
    state.counters["miss_probe_iters_max"] = Quantile(miss_probe_iterations, 1.0);
    state.counters["miss_iters_median"] = Quantile(miss_capped_iterations, 0.5);
  }
  for (const auto& [name, diffs] : per_region) {
    diffs.Report(state, "region" + name);
  }
}
BENCHMARK(BM_NmpcReplayCappedVsConverged)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace
