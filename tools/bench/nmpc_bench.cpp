// Cost of the on-board NMPC (docs/design.md section 7.7) in a synthetic closed loop: the NMPC at
// 50 Hz drives the kinematic model at 26 km/h for 20 s along a curvy path, references 1 s ahead:
// a circle of R 10 m entered in its steady state, then a slalom at ~80 % of the steering rate.
// Targets (experiment configuration, arg cap 0): median <= 1.5 ms, p99 <= 6 ms, >= 99.5 %
// converged or capped. Wall-clock figures only: nothing here feeds back into a result.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "control/kinematic_model.h"
#include "control/messages.h"
#include "control/nmpc.h"
#include "physics/units.h"
#include "tests/control/reference_path.h"

namespace {

using namespace teleopsim::control;
using teleopsim::units::kKmhPerMps;

constexpr double kSpeed = 26.0 / kKmhPerMps;  // m/s
constexpr double kDt = 0.02;                  // NMPC period, s
constexpr double kLookahead = 1.0;            // reference this far ahead at V_ref, s
constexpr int kSolves = 1000;                 // 20 s
constexpr double kRadius = 10.0;              // m
constexpr double kCircleEnd = 90.0;           // m of path
constexpr double kRampEnd = 100.0;            // curvature back to 0 over 10 m
constexpr double kSlalomKappa = 0.07;   // 1/m: steering rate 2 pi L kappa V / period = 0.31 rad/s
constexpr double kSlalomPeriod = 24.0;  // m

double Curvature(double s) {
  if (s < kCircleEnd) {
    return 1.0 / kRadius;
  }
  if (s < kRampEnd) {
    return (kRampEnd - s) / (kRampEnd - kCircleEnd) / kRadius;
  }
  return kSlalomKappa * std::sin(2.0 * std::numbers::pi * (s - kRampEnd) / kSlalomPeriod);
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
}

// Steady turn of the kinematic model on the circle.
KinematicState SteadyStart() {
  const KinematicModelParams p;
  const auto [delta, beta] = testing_path::SteadyTurn(p.wheelbase_m, p.cg_to_rear_m, kRadius);
  return {{0.0, 0.0, -beta}, kSpeed, delta};
}

// One closed loop; `shadow`, if given, solves every sample to convergence from the same inputs
// and the largest node distance between the two predicted paths is collected.
struct Loop {
  std::vector<double> solve_ms;
  std::vector<double> iterations;
  std::vector<double> path_diff_m;
  std::vector<double> cold_ms;  // the first solve
  double cold_iterations = 0.0;
  int converged = 0;
  int capped = 0;
  int failed = 0;
  double max_cte_m = 0.0;
};

// The budget of arg `cap`: 0 is the experiments' (the defaults: iteration cap and step
// tolerance), N > 0 a plain cap of N iterations.
NmpcParams Budget(std::int64_t cap) {
  NmpcParams params;
  if (cap > 0) {
    params.max_iterations = static_cast<int>(cap);
    params.step_tol = 0.0;
  }
  return params;
}

Loop RunLoop(const NmpcParams& params, bool with_shadow) {
  static const testing_path::ReferencePath path(Curvature, kSpeed * (kSolves * kDt + 2.0));
  const KinematicModelParams plant;
  Nmpc nmpc(params);
  std::optional<Nmpc> shadow;
  if (with_shadow) {
    NmpcParams converged = params;
    converged.max_iterations = 100;
    converged.step_tol = 0.0;
    shadow.emplace(converged);
  }
  KinematicState state = SteadyStart();
  std::size_t hint = 0;
  Loop loop;
  for (int i = 0; i < kSolves; ++i) {
    hint = path.Closest(state.X_WV, hint);
    loop.max_cte_m = std::max(loop.max_cte_m, std::abs(path.CrossTrack(state.X_WV, hint)));
    const NmpcMeasurement m{state.X_WV, state.speed, state.road_wheel};
    const NmpcReference r{path.Reference(hint, kSpeed * kLookahead), kSpeed};
    const NmpcOutput out = nmpc.Solve(m, r);
    if (shadow) {
      const NmpcOutput best = shadow->Solve(m, r);
      double d = 0.0;
      for (std::size_t k = 0; k < out.path.size(); ++k) {
        d = std::max(d, std::hypot(out.path[k].x - best.path[k].x, out.path[k].y - best.path[k].y));
      }
      loop.path_diff_m.push_back(d);
    }
    // The first solve is the cold start: timed apart from the warm ones.
    if (i > 0) {
      loop.solve_ms.push_back(out.solve_ms);
      loop.iterations.push_back(out.iterations);
    } else {
      loop.cold_ms.push_back(out.solve_ms);
      loop.cold_iterations = out.iterations;
    }
    loop.converged += out.status == NmpcStatus::kConverged ? 1 : 0;
    loop.capped += out.status == NmpcStatus::kCapped ? 1 : 0;
    loop.failed += out.status == NmpcStatus::kFailed ? 1 : 0;
    // The model's speed loop starts each period at the requested acceleration.
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int j = 0; j < 20; ++j) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
    }
  }
  return loop;
}

// Solve time per warm solve and iterations; arg = the budget (Budget).
void BM_NmpcClosedLoop(benchmark::State& state) {
  const NmpcParams params = Budget(state.range(0));
  Loop all;
  for (auto _ : state) {
    const Loop loop = RunLoop(params, false);
    all.solve_ms.insert(all.solve_ms.end(), loop.solve_ms.begin(), loop.solve_ms.end());
    all.iterations.insert(all.iterations.end(), loop.iterations.begin(), loop.iterations.end());
    all.cold_ms.insert(all.cold_ms.end(), loop.cold_ms.begin(), loop.cold_ms.end());
    all.cold_iterations = loop.cold_iterations;
    all.converged += loop.converged;
    all.capped += loop.capped;
    all.failed += loop.failed;
    all.max_cte_m = std::max(all.max_cte_m, loop.max_cte_m);
  }
  const double solves = all.converged + all.capped + all.failed;
  state.counters["median_ms"] = Quantile(all.solve_ms, 0.5);
  state.counters["p90_ms"] = Quantile(all.solve_ms, 0.9);
  state.counters["p99_ms"] = Quantile(all.solve_ms, 0.99);
  state.counters["max_ms"] = Quantile(all.solve_ms, 1.0);
  state.counters["iters_median"] = Quantile(all.iterations, 0.5);
  state.counters["iters_max"] = Quantile(all.iterations, 1.0);
  state.counters["cold_ms_median"] = Quantile(all.cold_ms, 0.5);
  state.counters["cold_iters"] = all.cold_iterations;
  state.counters["converged_pct"] = 100.0 * all.converged / solves;
  state.counters["capped_pct"] = 100.0 * all.capped / solves;
  state.counters["failed"] = all.failed;
  state.counters["max_cte_m"] = all.max_cte_m;
}
BENCHMARK(BM_NmpcClosedLoop)
    ->ArgName("cap")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(10)
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// The cap's price in plan quality: the capped plan against a converged one (cap 100) from the
// same measurements and references, largest node distance per sample.
void BM_NmpcCappedVsConverged(benchmark::State& state) {
  const NmpcParams params = Budget(state.range(0));
  Loop loop;
  for (auto _ : state) {
    loop = RunLoop(params, true);
  }
  state.counters["path_diff_median_m"] = Quantile(loop.path_diff_m, 0.5);
  state.counters["path_diff_p99_m"] = Quantile(loop.path_diff_m, 0.99);
  state.counters["path_diff_max_m"] = Quantile(loop.path_diff_m, 1.0);
  state.counters["max_cte_m"] = loop.max_cte_m;
}
BENCHMARK(BM_NmpcCappedVsConverged)
    ->ArgName("cap")
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
