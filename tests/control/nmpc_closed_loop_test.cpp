// The NMPC in closed loop on the kinematic model (circle, lane change, yaw wrapping,
// reproducibility, a yaw disturbance cancelled by its offset) and the converged probe the replay
// benchmark compares capped solves with.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "control/nmpc.h"
#include "tests/control/nmpc_loop.h"

namespace teleopsim::control {
namespace {

using namespace testing_nmpc;

TEST(NmpcClosedLoop, TracksACircle) {
  Nmpc nmpc{NmpcParams{}};
  const Circle circle;
  const LoopResult r = RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 500);
  EXPECT_LE(r.max_cte, kCircleTrackingTol);
  EXPECT_LE(r.max_speed, kSpeed + kBoundTol);
  EXPECT_LE(r.max_steer_step, nmpc.params().max_steer_rate_radps * kDt + kBoundTol);
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(NmpcClosedLoop, TracksALaneChange) {
  // ~3.5 m to the left over 40 m after 30 m of straight: curvature kappa0 sin(2 pi s / 40) with
  // kappa0 = 2 pi 3.5 / 40^2, well within the steering rate at 26 km/h (0.04 of 0.39 rad/s).
  constexpr double kLength = 40.0;
  constexpr double kOffset = 3.5;
  const double kappa0 = 2.0 * std::numbers::pi * kOffset / (kLength * kLength);
  const ReferencePath path(
      [&](double s) {
        return s > 30.0 && s < 30.0 + kLength
                   ? kappa0 * std::sin(2.0 * std::numbers::pi * (s - 30.0) / kLength)
                   : 0.0;
      },
      150.0, {0.0, 0.0, 0.0});
  Nmpc nmpc{NmpcParams{}};
  const LoopResult r = RunLoop(&nmpc, path, {{0.0, 0.0, 0.0}, kSpeed, 0.0}, kConstantSpeed, 600);
  EXPECT_LE(r.max_cte, kLaneChangeTrackingTol);
  EXPECT_NEAR(r.states.back().X_WV.y, path.back().y, kLaneChangeTrackingTol);
  EXPECT_LE(r.max_speed, kSpeed + kBoundTol);
  EXPECT_LE(r.max_steer_step, nmpc.params().max_steer_rate_radps * kDt + kBoundTol);
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(NmpcClosedLoop, YawWrappingDoesNotMatter) {
  // The same drive with the measured and reference yaw wrapped to (-pi, pi]: over two laps of
  // the circle the wrapped yaw jumps twice.
  const Circle circle;
  Nmpc continuous{NmpcParams{}};
  Nmpc wrapped{NmpcParams{}};
  const LoopResult a = RunLoop(&continuous, circle.path, circle.Start(), kConstantSpeed, 1000);
  const LoopResult b =
      RunLoop(&wrapped, circle.path, circle.Start(), kConstantSpeed, 1000, [](const Pose2& p) {
        return Pose2{p.x, p.y, std::remainder(p.yaw, 2.0 * std::numbers::pi)};
      });
  ASSERT_GT(a.states.back().X_WV.yaw, 4.0 * std::numbers::pi);
  for (std::size_t i = 0; i < a.outputs.size(); ++i) {
    ASSERT_NEAR(a.outputs[i].road_wheel_cmd, b.outputs[i].road_wheel_cmd, kWrapTol) << i;
    ASSERT_NEAR(a.outputs[i].accel_cmd, b.outputs[i].accel_cmd, kWrapTol) << i;
  }
}

TEST(NmpcClosedLoop, SameInputsGiveBitIdenticalCommands) {
  const Circle circle;
  const auto run = [&] {
    Nmpc nmpc{NmpcParams{}};
    LoopResult r = RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 100);
    // The fallback chain and a cold restart are part of the sequence.
    nmpc.ForceFailures(4);
    const LoopResult tail = RunLoop(&nmpc, circle.path, r.states.back(), kConstantSpeed, 40);
    r.outputs.insert(r.outputs.end(), tail.outputs.begin(), tail.outputs.end());
    return r.outputs;
  };
  const std::vector<NmpcOutput> a = run();
  const std::vector<NmpcOutput> b = run();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].road_wheel_cmd, b[i].road_wheel_cmd) << i;
    EXPECT_EQ(a[i].accel_cmd, b[i].accel_cmd) << i;
    EXPECT_EQ(a[i].status, b[i].status) << i;
    EXPECT_EQ(a[i].fallback, b[i].fallback) << i;
    EXPECT_EQ(a[i].iterations, b[i].iterations) << i;
    ASSERT_EQ(a[i].path.size(), b[i].path.size());
    for (std::size_t k = 0; k < a[i].path.size(); ++k) {
      EXPECT_EQ(a[i].path[k].x, b[i].path[k].x);
      EXPECT_EQ(a[i].path[k].y, b[i].path[k].y);
      EXPECT_EQ(a[i].path[k].yaw, b[i].path[k].yaw);
    }
  }
}

// The kinematic plant with a constant extra yaw rate d_r (what a steady crosswind or compliance
// does to the car) on a straight; `told`: the NMPC is given d_r as its yaw-rate offset, as the
// disturbance estimator would. The largest |cte| over the last `settled_steps` solves.
double SteadyCteUnderYawDisturbance(double d_r, bool told, int steps, int settled_steps) {
  const ReferencePath path([](double) { return 0.0; }, 150.0, {0.0, 0.0, 0.0});
  const KinematicModelParams plant;
  Nmpc nmpc{NmpcParams{}};
  KinematicState state{{0.0, 0.0, 0.0}, kSpeed, 0.0};
  std::size_t hint = 0;
  double worst = 0.0;
  for (int step = 0; step < steps; ++step) {
    hint = path.Closest(state.X_WV, hint);
    if (step >= steps - settled_steps)
      worst = std::max(worst, std::abs(path.CrossTrack(state.X_WV, hint)));
    NmpcMeasurement m{state.X_WV, state.speed, state.road_wheel};
    m.yaw_rate_offset = told ? d_r : 0.0;
    const NmpcOutput out = nmpc.Solve(m, {path.Reference(hint, kSpeed * kLookahead), kSpeed});
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
      state.X_WV.yaw += d_r * kDt / 20.0;
    }
  }
  EXPECT_EQ(nmpc.stats().failed, 0);
  return worst;
}

TEST(NmpcClosedLoop, TheYawRateOffsetCancelsAYawDisturbance) {
  // 0.05 rad/s (a 0.007 1/m curvature at 26 km/h) for 6 s, the last 2 s settled. Told, the
  // NMPC's model is the plant's: measured 0.15 mm, the one-iteration cap's residual; 3x that.
  // Not told, it re-plans from the measured pose every 20 ms and rides 94 mm off the line
  // (linear in d_r: 37 mm at 0.02 rad/s); at least half that, or the case tests nothing.
  constexpr double kYawDisturbance = 0.05;                            // rad/s
  constexpr double kToldMeasured = 0.15e-3, kUntoldMeasured = 0.094;  // m
  const double told = SteadyCteUnderYawDisturbance(kYawDisturbance, true, 300, 100);
  const double untold = SteadyCteUnderYawDisturbance(kYawDisturbance, false, 300, 100);
  EXPECT_LE(told, 3.0 * kToldMeasured);
  EXPECT_GE(untold, 0.5 * kUntoldMeasured);
}

// --- The converged probe -------------------------------------------------------------------

void ExpectBitIdentical(const NmpcOutput& a, const NmpcOutput& b, std::size_t i) {
  EXPECT_EQ(a.road_wheel_cmd, b.road_wheel_cmd) << i;
  EXPECT_EQ(a.accel_cmd, b.accel_cmd) << i;
  EXPECT_EQ(a.status, b.status) << i;
  EXPECT_EQ(a.fallback, b.fallback) << i;
  EXPECT_EQ(a.iterations, b.iterations) << i;
  ASSERT_EQ(a.path.size(), b.path.size()) << i;
  for (std::size_t k = 0; k < a.path.size(); ++k) {
    EXPECT_EQ(a.path[k].x, b.path[k].x) << i;
    EXPECT_EQ(a.path[k].y, b.path[k].y) << i;
    EXPECT_EQ(a.path[k].yaw, b.path[k].yaw) << i;
  }
}

double MaxPathDistance(const NmpcOutput& a, const NmpcOutput& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < std::min(a.path.size(), b.path.size()); ++k) {
    worst = std::max(worst, std::hypot(a.path[k].x - b.path[k].x, a.path[k].y - b.path[k].y));
  }
  return worst;
}

TEST(NmpcProbe, LeavesTheControllerBitIdentical) {
  // The closed-loop circle, then the fallback chain and a cold restart: one controller probed
  // (to convergence) before every solve, one never.
  const Circle circle;
  int probes = 0;
  const auto run = [&](bool probe) {
    Nmpc nmpc{NmpcParams{}};
    const auto before = [&](const NmpcMeasurement& m, const NmpcReference& r) {
      if (probe) {
        nmpc.ProbeConverged(m, r, 50);
        ++probes;
      }
    };
    LoopResult r =
        RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 100, nullptr, before);
    nmpc.ForceFailures(4);
    const LoopResult tail =
        RunLoop(&nmpc, circle.path, r.states.back(), kConstantSpeed, 40, nullptr, before);
    r.outputs.insert(r.outputs.end(), tail.outputs.begin(), tail.outputs.end());
    return std::pair(r.outputs, nmpc.stats());
  };
  const auto [plain, plain_stats] = run(false);
  const auto [probed, probed_stats] = run(true);
  ASSERT_EQ(probes, 140);
  ASSERT_EQ(plain.size(), probed.size());
  for (std::size_t i = 0; i < plain.size(); ++i) {
    ExpectBitIdentical(plain[i], probed[i], i);
  }
  EXPECT_EQ(plain_stats.solves, probed_stats.solves);
  EXPECT_EQ(plain_stats.converged, probed_stats.converged);
  EXPECT_EQ(plain_stats.capped, probed_stats.capped);
  EXPECT_EQ(plain_stats.failed, probed_stats.failed);
  EXPECT_EQ(plain_stats.shifted_plan, probed_stats.shifted_plan);
  EXPECT_EQ(plain_stats.safe_tracker, probed_stats.safe_tracker);
  EXPECT_EQ(plain_stats.cold_starts, probed_stats.cold_starts);
  EXPECT_EQ(plain_stats.iterations, probed_stats.iterations);
  EXPECT_EQ(plain_stats.max_iterations_seen, probed_stats.max_iterations_seen);
}

TEST(NmpcProbe, AtTheControllersCapReproducesTheNextSolve) {
  // The probe's start is the next solve's: with that solve's own cap (cold first, then warm) and
  // step rules it takes the same steps, bit for bit, in its fresh application; without a grip
  // estimate and with one the circle's turn (5.2 m/s^2) puts near the limit (65 % of 8).
  const Circle circle;
  const NmpcParams params;
  for (const double capacity : {std::numeric_limits<double>::infinity(), 8.0}) {
    Nmpc nmpc{params};
    std::vector<NmpcOutput> probes;
    const auto before = [&](NmpcMeasurement& m, const NmpcReference& r) {
      m.lateral_capacity = capacity;
      const bool cold = probes.empty();
      probes.push_back(nmpc.ProbeConverged(
          m, r, cold ? params.cold_max_iterations : params.max_iterations, ProbeStop::kStepRules));
    };
    const LoopResult r =
        RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 100, nullptr, before);
    ASSERT_EQ(probes.size(), r.outputs.size());
    for (std::size_t i = 0; i < probes.size(); ++i) {
      ExpectBitIdentical(probes[i], r.outputs[i], i);
    }
  }
}

TEST(NmpcProbe, ConvergesWhereTheCappedPlansSettle) {
  // In the circle's steady state every problem is the last one rotated, so the capped plans
  // settle on the converged one; the probe must converge there.
  const Circle circle;
  Nmpc nmpc{NmpcParams{}};
  const LoopResult r = RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 500);
  KinematicState state = r.states.back();
  const std::size_t hint = circle.path.Closest(state.X_WV, 0);
  const NmpcMeasurement m{state.X_WV, state.speed, state.road_wheel};
  const NmpcReference ref{circle.path.Reference(hint, kSpeed * kLookahead), kSpeed};
  const NmpcOutput probe = nmpc.ProbeConverged(m, ref, 50);
  const NmpcOutput capped = nmpc.Solve(m, ref);
  ASSERT_EQ(probe.status, NmpcStatus::kConverged);
  ASSERT_EQ(capped.status, NmpcStatus::kCapped);
  EXPECT_GT(probe.iterations, capped.iterations);
  EXPECT_LE(MaxPathDistance(probe, capped), kSettledCapTol);
}

}  // namespace
}  // namespace teleopsim::control
