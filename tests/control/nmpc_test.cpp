// The on-board NMPC controller (docs/design.md section 7): warm start, bounds, the fallback
// chain, the realtime deadline and the step tolerances, in its closed loop on the kinematic model.
#include "control/nmpc.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>

#include "control/kinematic_model.h"
#include "control/messages.h"
#include "physics/units.h"
#include "tests/control/nmpc_loop.h"

namespace teleopsim::control {
namespace {

using namespace testing_nmpc;

// --- The controller ------------------------------------------------------------------------

TEST(Nmpc, WarmStartNeedsFewerIterationsThanTheColdStart) {
  NmpcParams params;
  params.max_iterations = 50;  // converge every solve, so the counts compare
  params.step_tol = 0.0;
  Nmpc nmpc(params);
  const Circle circle;
  const LoopResult r = RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 25);
  const int cold = r.outputs.front().iterations;
  EXPECT_EQ(r.outputs.front().status, NmpcStatus::kConverged);
  for (std::size_t i = 1; i < r.outputs.size(); ++i) {
    EXPECT_EQ(r.outputs[i].status, NmpcStatus::kConverged);
    EXPECT_LT(r.outputs[i].iterations, cold) << "solve " << i;
  }
}

TEST(Nmpc, UnreachableReferenceGivesBoundedCommands) {
  const NmpcParams params;
  Nmpc nmpc(params);
  KinematicState state{{0.0, 0.0, 0.0}, kSpeed, 0.0};
  const KinematicModelParams plant;
  for (int step = 0; step < 100; ++step) {
    // 30 m to the side of the car, always.
    const Pose2 ref{state.X_WV.x - 30.0 * std::sin(state.X_WV.yaw),
                    state.X_WV.y + 30.0 * std::cos(state.X_WV.yaw), state.X_WV.yaw};
    NmpcOutput out;
    ASSERT_NO_THROW(out = nmpc.Solve({state.X_WV, state.speed, state.road_wheel}, {ref, kSpeed}));
    EXPECT_NE(out.status, NmpcStatus::kFailed) << "step " << step;
    EXPECT_LE(std::abs(out.road_wheel_cmd), params.max_road_wheel_rad + kBoundTol);
    EXPECT_LE(std::abs(out.road_wheel_cmd - state.road_wheel),
              params.max_steer_rate_radps * kDt + kBoundTol);
    EXPECT_GE(out.accel_cmd, -params.max_decel_mps2 - kBoundTol);
    EXPECT_LE(out.accel_cmd, params.max_accel_mps2 + kBoundTol);
    ASSERT_EQ(out.path.size(), 51u);
    for (const Pose2& p : out.path) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw));
    }
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
    }
  }
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(Nmpc, SpeedAboveALoweredLimitStaysFeasible) {
  // The operator drops V_ref from 26 to 15 km/h: the plan must brake, never fail.
  const NmpcParams params;
  Nmpc nmpc(params);
  const Circle circle;
  const double low = 15.0 / units::kKmhPerMps;
  const LoopResult r = RunLoop(
      &nmpc, circle.path, circle.Start(), [&](double t) { return t < 0.5 ? kSpeed : low; }, 150);
  for (std::size_t i = 0; i < r.outputs.size(); ++i) {
    EXPECT_NE(r.outputs[i].status, NmpcStatus::kFailed) << "solve " << i;
  }
  EXPECT_LT(r.outputs[26].accel_cmd, -1.0);  // braking at once
  // The ramp max(V_ref, v_0 - max_decel t / 2) reaches 15 km/h within 1 s.
  EXPECT_LE(r.states.back().speed, low + kBoundTol);
}

TEST(Nmpc, AZeroLimitKeepsTheProblemStructure) {
  // V_ref 0 at a standstill makes the speed bounds of every node coincide at 0; those speeds
  // must stay variables (Ipopt reuses the first solve's structure), so the car sets off when
  // the limit rises, and stops again when it drops back to 0.
  const NmpcParams params;
  Nmpc nmpc(params);
  const Circle circle;
  KinematicState start = circle.Start();
  start.speed = 0.0;
  const LoopResult go = RunLoop(
      &nmpc, circle.path, start, [](double t) { return t < 0.5 ? 0.0 : kSpeed; }, 250);
  EXPECT_GE(go.states.back().speed, 0.9 * kSpeed);
  const LoopResult stop = RunLoop(
      &nmpc, circle.path, go.states.back(), [](double) { return 0.0; }, 150);
  EXPECT_LE(stop.states.back().speed, kStandstillTol);
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(Nmpc, ForcedFailuresWalkTheFallbackChain) {
  NmpcParams params;
  ASSERT_EQ(params.max_consecutive_failures, 3);
  Nmpc nmpc(params);
  const Circle circle;
  KinematicState state = circle.Start();
  const KinematicModelParams plant;
  std::size_t hint = 0;
  const auto solve = [&] {
    hint = circle.path.Closest(state.X_WV, hint);
    const NmpcOutput out = nmpc.Solve({state.X_WV, state.speed, state.road_wheel},
                                      {circle.path.Reference(hint, kSpeed), kSpeed});
    EXPECT_LE(std::abs(out.road_wheel_cmd - state.road_wheel),
              params.max_steer_rate_radps * kDt + kBoundTol);
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
    }
    return out;
  };
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(solve().fallback, NmpcFallback::kNone);
  }
  const Pose2 plan_node2 = solve().path[2];
  nmpc.ForceFailures(3);
  const NmpcOutput first = solve();
  EXPECT_EQ(first.status, NmpcStatus::kFailed);
  EXPECT_EQ(first.fallback, NmpcFallback::kShiftedPlan);
  // The previous plan shifted by one interval: its node 2 is now node 1.
  EXPECT_EQ(first.path[1].x, plan_node2.x);
  EXPECT_EQ(first.path[1].y, plan_node2.y);
  EXPECT_EQ(solve().fallback, NmpcFallback::kShiftedPlan);
  const NmpcOutput tracker = solve();
  EXPECT_EQ(tracker.fallback, NmpcFallback::kSafeTracker);
  EXPECT_GT(tracker.road_wheel_cmd, 0.0);  // toward the reference, inside the left turn
  EXPECT_LT(tracker.accel_cmd, 0.0);       // slowing toward the safe speed
  const NmpcOutput recovered = solve();
  EXPECT_NE(recovered.status, NmpcStatus::kFailed);
  EXPECT_EQ(recovered.fallback, NmpcFallback::kColdStart);
  EXPECT_EQ(solve().fallback, NmpcFallback::kNone);

  const NmpcStats& s = nmpc.stats();
  EXPECT_EQ(s.solves, 16);
  EXPECT_EQ(s.failed, 3);
  EXPECT_EQ(s.converged + s.capped, 13);
  EXPECT_EQ(s.shifted_plan, 2);
  EXPECT_EQ(s.safe_tracker, 1);
  EXPECT_EQ(s.cold_starts, 1);

  // Without a plan (first solve, or after Reset) a failure goes straight to the safe tracker.
  nmpc.Reset();
  nmpc.ForceFailures(1);
  EXPECT_EQ(solve().fallback, NmpcFallback::kSafeTracker);
  EXPECT_EQ(solve().fallback, NmpcFallback::kColdStart);
  EXPECT_EQ(nmpc.stats().safe_tracker, 2);
  EXPECT_EQ(nmpc.stats().cold_starts, 2);
}

TEST(Nmpc, RealtimeDeadlineCapsTheSolve) {
  NmpcParams params;
  params.realtime_deadline_ms = 1e-9;  // passed before Ipopt's first callback
  Nmpc nmpc(params);
  const Circle circle;
  const KinematicState start = circle.Start();
  const NmpcOutput out = nmpc.Solve({start.X_WV, start.speed, start.road_wheel},
                                    {circle.path.Reference(0, kSpeed), kSpeed});
  EXPECT_EQ(out.status, NmpcStatus::kCapped);
  EXPECT_EQ(out.iterations, 0);
  EXPECT_EQ(out.fallback, NmpcFallback::kNone);
}

TEST(Nmpc, StepToleranceEndsAWarmSolveOnceItsStepIsSmall) {
  // The same circle with a generous iteration cap, once run to Ipopt's tolerance and once with
  // a step tolerance: the latter stops earlier, as capped, after at least one iteration.
  NmpcParams params;
  params.max_iterations = 20;
  params.step_tol = 0.0;
  Nmpc converging(params);
  params.step_tol = 0.2;
  Nmpc settling(params);
  const Circle circle;
  const LoopResult full = RunLoop(&converging, circle.path, circle.Start(), kConstantSpeed, 25);
  const LoopResult cut = RunLoop(&settling, circle.path, circle.Start(), kConstantSpeed, 25);
  int full_iterations = 0, cut_iterations = 0;
  for (std::size_t i = 1; i < cut.outputs.size(); ++i) {
    EXPECT_EQ(full.outputs[i].status, NmpcStatus::kConverged) << i;
    EXPECT_EQ(cut.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_GE(cut.outputs[i].iterations, 1) << i;
    full_iterations += full.outputs[i].iterations;
    cut_iterations += cut.outputs[i].iterations;
  }
  EXPECT_LT(cut_iterations, full_iterations);
  EXPECT_EQ(cut.outputs.front().status, NmpcStatus::kConverged);  // a cold solve converges
  EXPECT_LT(cut.max_cte, 0.1);
}

TEST(Nmpc, NearTheFrictionLimitAWarmSolveUsesItsOwnStepTolerance) {
  // The circle's steady turn asks 5.2 m/s^2: 65 % of a capacity of 8 (near the limit at 60 %),
  // 26 % of 20. There, near_limit_step_tol 0 runs the warm solves to Ipopt's tolerance while
  // 0.2 (step_tol's) stops them early; far from the limit the two controllers are identical.
  const Circle circle;
  const auto loop = [&](double capacity, double near_limit_step_tol) {
    NmpcParams params;
    params.max_iterations = 50;
    params.near_limit_step_tol = near_limit_step_tol;
    Nmpc nmpc(params);
    const auto with_capacity = [capacity](NmpcMeasurement& m, const NmpcReference&) {
      m.lateral_capacity = capacity;
    };
    return RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 10, nullptr, with_capacity);
  };
  const LoopResult near_tight = loop(8.0, 0.0);
  const LoopResult near_loose = loop(8.0, 0.2);
  const LoopResult far_tight = loop(20.0, 0.0);
  const LoopResult far_loose = loop(20.0, 0.2);
  int tight_iterations = 0, loose_iterations = 0;
  for (std::size_t i = 1; i < near_tight.outputs.size(); ++i) {
    EXPECT_EQ(near_tight.outputs[i].status, NmpcStatus::kConverged) << i;
    EXPECT_EQ(near_loose.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_EQ(far_tight.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_EQ(far_tight.outputs[i].iterations, far_loose.outputs[i].iterations) << i;
    EXPECT_EQ(far_tight.outputs[i].road_wheel_cmd, far_loose.outputs[i].road_wheel_cmd) << i;
    tight_iterations += near_tight.outputs[i].iterations;
    loose_iterations += near_loose.outputs[i].iterations;
  }
  EXPECT_GT(tight_iterations, loose_iterations);
}

}  // namespace
}  // namespace teleopsim::control
