#pragma once
// The NMPC tests' shared constants and closed loop: the NMPC at 50 Hz on the kinematic model.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <utility>

#include "control/kinematic_model.h"
#include "control/messages.h"
#include "control/nmpc.h"
#include "physics/units.h"
#include "tests/control/reference_path.h"

namespace teleopsim::control::testing_nmpc {

// Central differences with a step of 1e-6 relative are accurate to ~1e-9 relative on these
// smooth functions. 1e-5 leaves margin and still catches any wrong term (those are off by O(1)).
constexpr double kDerivativeRelTol = 1e-5;
constexpr double kFiniteDifferenceStep = 1e-6;  // relative to max(1, |x|)
// One RK4 step per 20 ms interval against the kinematic model's 1 ms fourth-order steps over
// the 1 s horizon: both integrate the same ODE, ~1e-8 m apart.
constexpr double kModelPositionTol = 1e-6;  // m
constexpr double kModelYawTol = 1e-7;       // rad
// Speed and steer are exact in both; 1000 rounded 1 ms steps leave ~4e-11.
constexpr double kModelLinearTol = 1e-9;  // m/s, rad
// Bounds are honoured exactly (Ipopt projects its final iterate into the original bounds); the
// plant's speed loop follows the request within rounding.
constexpr double kBoundTol = 1e-9;
// A warm plan at mu 1e-5 holds v ~0.01 m/s under a binding V_ref (nmpc.h).
constexpr double kStandstillTol = 0.05;  // m/s
// Tracking: the kinematic plant with the NMPC's own model, references 1 s ahead on the path.
// The circle is entered in its steady state, so the error is the one-iteration cap's residual
// (measured 0.86 mm; 3x); in the lane change the terminal-pose cost cuts the S (measured
// 19.7 mm, with the tuned w_lat = w_yaw = 30; 1.5x: the run is deterministic, and a regression of
// the model, cost or warm start shows far above).
constexpr double kCircleTrackingTol = 0.0026;    // m
constexpr double kLaneChangeTrackingTol = 0.03;  // m
// Two wrappings of the same yaw differ by 2 pi in the last bits only.
constexpr double kWrapTol = 1e-8;
// The one-iteration plan's distance from the converged one on the settled circle: measured
// 4.5 mm, about 3x (nmpc.h quotes 1.4 cm on the circle-then-slalom benchmark).
constexpr double kSettledCapTol = 0.015;  // m

constexpr double kSpeed = 26.0 / units::kKmhPerMps;  // m/s
constexpr double kDt = 0.02;                         // NMPC period, s
constexpr double kLookahead = 1.0;                   // reference this far ahead at V_ref, s
constexpr auto kConstantSpeed = [](double) { return kSpeed; };

using testing_path::ReferencePath;

// Steady state of the NMPC's model on a circle of radius R: road-wheel angle and slip.
inline std::pair<double, double> SteadyTurn(double radius) {
  const NmpcParams p;
  return testing_path::SteadyTurn(p.wheelbase_m, p.cg_to_rear_m, radius);
}

struct LoopResult {
  double max_cte = 0.0;         // m
  double max_speed = 0.0;       // plant, m/s
  double max_steer_step = 0.0;  // |command - measured road wheel| per period, rad
  std::vector<NmpcOutput> outputs;
  std::vector<KinematicState> states;  // before each solve
};

// The NMPC at 50 Hz on the kinematic model (1 ms steps, its rate-limited actuator). The model's
// speed loop v' = k (target - v) gets target = v + a / k, so it starts each period at the
// requested acceleration a and reaches v + a dt (1 - k dt / 2): never above the plan's v_1.
// `before_solve` sees each solve's inputs first (probes) and may add to the measurement.
inline LoopResult RunLoop(
    Nmpc* nmpc, const ReferencePath& path, KinematicState state,
    const std::function<double(double)>& v_ref, int steps,
    const std::function<Pose2(const Pose2&)>& wrap = nullptr,
    const std::function<void(NmpcMeasurement&, const NmpcReference&)>& before_solve = nullptr) {
  const KinematicModelParams plant;
  LoopResult result;
  std::size_t hint = 0;
  for (int step = 0; step < steps; ++step) {
    const double t = step * kDt;
    hint = path.Closest(state.X_WV, hint);
    result.max_cte = std::max(result.max_cte, std::abs(path.CrossTrack(state.X_WV, hint)));
    NmpcMeasurement m{state.X_WV, state.speed, state.road_wheel};
    NmpcReference r{path.Reference(hint, v_ref(t) * kLookahead), v_ref(t)};
    if (wrap) {
      m.X_WV = wrap(m.X_WV);
      r.X_WR = wrap(r.X_WR);
    }
    result.states.push_back(state);
    if (before_solve) {
      before_solve(m, r);
    }
    const NmpcOutput out = nmpc->Solve(m, r);
    result.max_steer_step =
        std::max(result.max_steer_step, std::abs(out.road_wheel_cmd - state.road_wheel));
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
      result.max_speed = std::max(result.max_speed, state.speed);
    }
    result.outputs.push_back(out);
  }
  return result;
}

// The circle of radius 10 m (the benchmark's), entered in its steady state.
struct Circle {
  static constexpr double kRadius = 10.0;
  ReferencePath path{[](double) { return 1.0 / kRadius; }, 200.0, {0.0, 0.0, 0.0}};
  KinematicState Start() const {
    const auto [delta, beta] = SteadyTurn(kRadius);
    return {{0.0, 0.0, -beta}, kSpeed, delta};
  }
};

}  // namespace teleopsim::control::testing_nmpc
