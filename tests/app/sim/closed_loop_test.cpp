// The closed loop of the paper's modes on a short track: every mode finishes and tracks as
// measured, runs are reproducible, the seed changes the delays, and the reset rule fires exactly
// when it should.
#include "app/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <string>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/run_csv.h"
#include "app/io/timeseries_reader.h"
#include "physics/units.h"

namespace teleopsim::app {
namespace {

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

constexpr double kIce = 0.08;  // half the friction the curve of A needs at 20 km/h

struct Fixture {
  Config config = ResolveWithVehicle(BuildSchema(), std::nullopt, {});
  physics::VehicleParams vehicle = VehicleParamsFrom(config);
  physics::Track track = physics::Track::Load(kData / "short.toml");

  RunSettings Settings(const std::string& mode, double speed_kmh, std::uint64_t seed) const {
    RunSettings s = RunSettingsFrom(config);
    s.mode = *FindMode(mode);
    s.speed_kmh = speed_kmh;
    s.seed = seed;
    return s;
  }
};

// What every paper mode measures at 20 km/h, seed 1, on the short track (release build, this
// model): the lap's RMS and largest cross-track error at the CG, and its mean speed.
struct Measured {
  const char* mode;
  double rms_cte_m, max_cte_m, mean_speed_mps;
};
constexpr Measured kMeasured[] = {
    {"nodelay-lookahead", 0.08737, 0.18280, 5.5294}, {"delay-lookahead", 0.02659, 0.04822, 5.5294},
    {"smith-lookahead", 0.08042, 0.16513, 5.5294},   {"nodelay-stanley", 0.02441, 0.04991, 5.5294},
    {"delay-stanley", 0.06155, 0.12642, 5.5294},     {"smith-stanley", 0.02769, 0.05082, 5.5294},
    {"nodelay-srpt", 0.01211, 0.02707, 5.3205},      {"delay-srpt", 0.01213, 0.02720, 5.3035},
};
// The runs are deterministic; the band is for another compiler or build type. Over seeds 1-5
// (other delay draws, an equally valid run) the delay modes' RMS and max spread by at most 3.5 %
// of their value (delay-stanley's max, 0.1264-0.1308 m), so +-10 % is ~3x that spread, and it is
// under a third of what each listed wrong model changes in at least one mode (measured): a
// look-ahead gain x1.2 +48 % RMS (nodelay), +300 % (delay); a Stanley gain x1.2 -33 % RMS
// (smith-stanley); SRPT without its disturbance estimate x3.5 (0.042 m).
constexpr double kTrackingRelTol = 0.10;
// Mean speed: seeds move it by < 0.01 %, the NMPC's own slowing in the curves (SRPT) is ~4 %.
constexpr double kMeanSpeedRelTol = 0.02;
// Modes 1-6 follow V_ref with the PI speed controller: the lap's mean speed is measured 0.026 m/s
// under V_ref (the curves' tyre drag, the integral's lag); 1.5x that. Without the integral term
// the drag is only balanced by kp times an error: 0.10 m/s under, measured.
constexpr double kSpeedLagMeasured = 0.0262;  // m/s
constexpr double kSpeedLagBound = 1.5 * kSpeedLagMeasured;

TEST(ClosedLoop, EveryPaperModeFinishesAndTracksAsMeasured) {
  const Fixture f;
  int checked = 0;
  for (const ModeInfo& m : Modes()) {
    if (m.human)
      continue;
    const auto measured =
        std::find_if(std::begin(kMeasured), std::end(kMeasured),
                     [&](const Measured& e) { return e.mode == std::string(m.name); });
    ASSERT_NE(measured, std::end(kMeasured)) << m.name << ": no measured values";
    ++checked;
    const RunResult r = RunClosedLoop(f.track, f.vehicle, f.Settings(m.name, 20.0, 1), false);
    EXPECT_TRUE(r.finished) << m.name;
    EXPECT_EQ(r.resets, 0) << m.name;
    EXPECT_NEAR(r.lap.rms_cte_m, measured->rms_cte_m, kTrackingRelTol * measured->rms_cte_m)
        << m.name;
    EXPECT_NEAR(r.lap.max_cte_m, measured->max_cte_m, kTrackingRelTol * measured->max_cte_m)
        << m.name;
    EXPECT_NEAR(r.lap.mean_speed_mps, measured->mean_speed_mps,
                kMeanSpeedRelTol * measured->mean_speed_mps)
        << m.name;
    if (m.driver != DriverKind::kReferencePose) {
      const double lag = 20.0 / units::kKmhPerMps - r.lap.mean_speed_mps;
      EXPECT_GT(lag, 0.0) << m.name;
      EXPECT_LT(lag, kSpeedLagBound) << m.name << ": the speed loop's steady error";
    }
    ASSERT_EQ(r.regions.size(), 3u);
    for (const RegionMetrics& region : r.regions)
      EXPECT_GT(region.time_s, 1.0) << m.name;
  }
  EXPECT_EQ(checked, static_cast<int>(std::size(kMeasured)));
}

TEST(ClosedLoop, SameSeedIsBitIdenticalOtherSeedChangesTheDelays) {
  const Fixture f;
  const RunResult a =
      RunClosedLoop(f.track, f.vehicle, f.Settings("smith-lookahead", 22, 7), false);
  const RunResult b =
      RunClosedLoop(f.track, f.vehicle, f.Settings("smith-lookahead", 22, 7), false);
  const RunResult c =
      RunClosedLoop(f.track, f.vehicle, f.Settings("smith-lookahead", 22, 8), false);
  EXPECT_EQ(FormatTimeseries(a.timeseries), FormatTimeseries(b.timeseries));
  EXPECT_EQ(a.lap.rms_cte_m, b.lap.rms_cte_m);
  EXPECT_NE(FormatTimeseries(a.timeseries), FormatTimeseries(c.timeseries));
}

TEST(ClosedLoop, NoDelayModesSeeNoDelay) {
  const Fixture f;
  const RunResult r =
      RunClosedLoop(f.track, f.vehicle, f.Settings("nodelay-stanley", 20, 1), false);
  // tau1 and tau2 are zero in every row, and no delayed pose is logged
  for (const TimeseriesSample& row : r.timeseries) {
    EXPECT_EQ(row.tau1, 0.0);
    EXPECT_EQ(row.tau2_transit, 0.0);
    EXPECT_EQ(row.tau2_age, 0.0);
    EXPECT_FALSE(row.delayed) << "no delayed pose in a no-delay mode";
  }
  EXPECT_GT(r.timeseries.size(), 100u);
}

TEST(ClosedLoop, DelayModesLogTransitAndAge) {
  const Fixture f;
  const RunResult r =
      RunClosedLoop(f.track, f.vehicle, f.Settings("delay-lookahead", 20, 3), false);
  double min_transit = 1.0, max_transit = 0.0, max_age = 0.0;
  for (std::size_t i = 50; i < r.timeseries.size(); ++i) {  // past the primed start
    const TimeseriesSample& row = r.timeseries[i];
    EXPECT_NEAR(row.tau1, 0.060, 1e-9) << "uplink tau1";
    const double transit = row.tau2_transit, age = row.tau2_age;
    min_transit = std::min(min_transit, transit);
    max_transit = std::max(max_transit, transit);
    max_age = std::max(max_age, age);
    EXPECT_GE(age, transit - 1e-9) << "a frame is at least as old as its transit";
  }
  EXPECT_GE(min_transit, 0.169 - 1e-6);
  EXPECT_LE(max_transit, 0.300 + 1e-6);
  EXPECT_LE(max_age, 0.300 + 1.0 / 30.0 + 1e-6);
}

// The short track with ice on the curve of A; `region_a_only`: A alone, so it is the last region.
physics::Track IcyShortTrack(bool region_a_only) {
  physics::TrackDef def = physics::LoadTrackDef(kData / "short.toml");
  if (region_a_only) {
    def.regions = {"A"};
    def.segments.resize(4);
  }
  for (int seg : {1, 2, 3})
    def.segments[seg].mu = kIce;
  return physics::Track(def);
}

TEST(ClosedLoop, AForcedDeviationTriggersExactlyOneReset) {
  const Fixture f;
  // ice on the curve of A: the car slides wide off the road; B and C have their normal grip
  const RunSettings s = f.Settings("delay-lookahead", 20, 1);
  const RunResult r = RunClosedLoop(IcyShortTrack(false), f.vehicle, s, false);
  EXPECT_GT(r.regions[0].max_cte_m, s.reset_cte_m);
  EXPECT_EQ(r.resets, 1);
  EXPECT_TRUE(r.regions[0].reset);
  EXPECT_FALSE(r.regions[1].reset);
  EXPECT_FALSE(r.regions[2].reset);
  EXPECT_TRUE(r.finished);
  // without the ice the same run has no reset at all
  const RunResult dry = RunClosedLoop(f.track, f.vehicle, s, false);
  EXPECT_EQ(dry.resets, 0);
  // after the reset B starts from its start on the centreline: a region as calm as on the dry
  // run (measured max 0.036 m after the reset, 0.048 m dry; bound 1.5x the dry run's)
  EXPECT_LT(r.regions[1].max_cte_m, 1.5 * dry.regions[1].max_cte_m);
}

TEST(ClosedLoop, ACarThatSlidesWideInTheLastRegionIsReset) {
  const Fixture f;
  // region A alone (it is the last), its curve icy: the car slides wide off the road in the last
  // region of the run, which must count as a reset there, as anywhere else (issue 16, defect 0)
  const RunSettings s = f.Settings("delay-lookahead", 20, 1);
  const RunResult r = RunClosedLoop(IcyShortTrack(true), f.vehicle, s, false);
  EXPECT_GT(r.regions[0].max_cte_m, s.reset_cte_m);
  EXPECT_EQ(r.resets, 1);
  EXPECT_TRUE(r.regions[0].reset);
  EXPECT_TRUE(r.lap.reset);
  // lost beyond lost_cte_m it never reached the end; else it arrived past the threshold
  EXPECT_EQ(r.finished, r.regions[0].max_cte_m <= s.lost_cte_m);
}

TEST(ClosedLoop, SrptWritesItsSolvesAndIsReproducibleApartFromSolveTimes) {
  const Fixture f;
  const RunResult a = RunClosedLoop(f.track, f.vehicle, f.Settings("delay-srpt", 20, 5), false);
  const RunResult b = RunClosedLoop(f.track, f.vehicle, f.Settings("delay-srpt", 20, 5), false);
  EXPECT_TRUE(a.finished);
  EXPECT_EQ(a.resets, 0);
  EXPECT_EQ(FormatTimeseries(a.timeseries), FormatTimeseries(b.timeseries));
  // nmpc.csv: identical but for the wall-clock solve_ms
  auto without_solve_ms = [](std::vector<NmpcSolveRecord> solves) {
    for (NmpcSolveRecord& solve : solves)
      solve.solve_ms = 0.0;
    return FormatNmpcLog(solves);
  };
  EXPECT_EQ(without_solve_ms(a.nmpc_solves), without_solve_ms(b.nmpc_solves));
  // 50 Hz solves over the run, with the reference pose logged in the timeseries
  EXPECT_NEAR(static_cast<double>(a.nmpc.solves), a.timing.sim_s * 50.0, 2.0);
  EXPECT_EQ(a.nmpc.failed, 0);
  EXPECT_TRUE(a.timeseries.back().reference) << "the reference pose";
  EXPECT_TRUE(a.timeseries.back().delayed) << "the delayed pose in a delay mode";
}

TEST(ClosedLoop, AForcedSolverFailureFallsBackAndTheCarFinishes) {
  const Fixture f;
  const RunSettings s = f.Settings("delay-srpt", 20, 2);
  // past max_consecutive_failures: shifted plans, the safe tracker, cold
  const RunProbes probes{.forced_failures_at_s = 3.0, .forced_failures = 6};
  const RunResult r = RunClosedLoop(f.track, f.vehicle, s, false, {}, {}, probes);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.nmpc.failed, 6);
  EXPECT_GT(r.nmpc.shifted_plan, 0);
  EXPECT_GT(r.nmpc.safe_tracker, 0);
  EXPECT_GT(r.nmpc.cold_starts, 0);
  EXPECT_EQ(r.resets, 0);
  EXPECT_TRUE(std::any_of(r.nmpc_solves.begin(), r.nmpc_solves.end(), [](const auto& solve) {
    return solve.fallback == control::NmpcFallback::kSafeTracker;
  }));
}

TEST(ClosedLoop, ACarThatStopsMakingProgressIsLostAndTheRunGoesOn) {
  const Fixture f;
  // V_ref 0.5 km/h: 0.5 m of track takes 3.6 s, longer than the stall time
  RunSettings s = f.Settings("delay-lookahead", 0.5, 1);
  s.stall_time_s = 2.0;
  const RunResult r = RunClosedLoop(f.track, f.vehicle, s, false);
  // every region ends stalled and is counted; the car is placed at the next start, and the
  // last one ends the run unfinished
  EXPECT_EQ(r.resets, static_cast<int>(r.regions.size()));
  for (const RegionMetrics& region : r.regions)
    EXPECT_TRUE(region.reset) << region.region;
  EXPECT_TRUE(r.lap.reset);
  EXPECT_FALSE(r.finished);
  // each region ends one stall time after its start: at 0.5 km/h the car gains 0.28 m in 2 s,
  // short of the 0.5 m that counts as progress (measured 5.999 s for 3 regions)
  EXPECT_NEAR(r.lap.time_s, s.stall_time_s * static_cast<double>(r.regions.size()), 0.01);
  // the same crawl without the rule only ends at max_time_s
  s.stall_time_s = 0.0;
  s.max_time_s = 30.0;
  const RunResult crawl = RunClosedLoop(f.track, f.vehicle, s, false);
  EXPECT_EQ(crawl.resets, 0);
  EXPECT_FALSE(crawl.finished);
}

// Smallest and largest grip estimate of the nmpc.csv solves with t in [t0, t1].
struct GripRange {
  double min = 1e9;
  double max = -1e9;
};
GripRange CapacityRange(const std::vector<NmpcSolveRecord>& solves, double t0, double t1) {
  GripRange range;
  // through the file's text and its reader, as a re-render sees it
  for (const NmpcSolve& solve : ParseNmpc(FormatNmpcLog(solves), "nmpc.csv")) {
    if (solve.t < t0 || solve.t > t1)
      continue;
    range.min = std::min(range.min, solve.lateral_capacity.value());
    range.max = std::max(range.max, solve.lateral_capacity.value());
  }
  return range;
}

TEST(ClosedLoop, SrptFinishesThePaperTrackAt26Kmh) {
  constexpr double kMuG = 0.33;  // region G's friction in assets/tracks/paper.toml
  const Fixture f;
  const physics::Track paper = physics::Track::Load(f.config.GetPath("track.file"));
  // C's RMS measured at seed 1 (release build): nodelay 0.0551 m, delay 0.0545 m; seeds 1-3
  // spread it by 0.6 %, and without the disturbance estimate it is 0.134 m (x2.4), so the band is
  // kTrackingRelTol of the measured value, as on the short track
  const std::pair<const char*, double> measured_c[] = {{"nodelay-srpt", 0.0551},
                                                       {"delay-srpt", 0.0545}};
  for (const auto& [mode, rms_c] : measured_c) {
    const RunResult r = RunClosedLoop(paper, f.vehicle, f.Settings(mode, 26, 1), false);
    EXPECT_TRUE(r.finished) << mode;
    EXPECT_EQ(r.nmpc.failed, 0) << mode;
    // the steer-rate limited double lane change: the NMPC slows down and stays close
    EXPECT_NEAR(r.regions[2].rms_cte_m, rms_c, kTrackingRelTol * rms_c) << mode;
    EXPECT_LT(r.regions[2].mean_speed_mps, 26.0 / units::kKmhPerMps) << mode;
    // the grip estimate (nmpc.csv): the dry R 15 m corner of A leaves it at the dry value, the
    // mu 0.33 U-turn of G (assets/tracks/paper.toml) brings it below that road's mu g = 3.24
    // m/s^2 (measured 1.76-1.80 m/s^2; lower bound the measured less 15 %)
    const GripRange a = CapacityRange(r.nmpc_solves, 0.0, r.regions[0].time_s);
    EXPECT_EQ(a.min, a.max) << mode;
    const GripRange lap = CapacityRange(r.nmpc_solves, 0.0, 1e9);
    EXPECT_EQ(a.max, lap.max) << mode;
    EXPECT_LT(lap.min, kMuG * units::kGravity) << mode;
    EXPECT_GT(lap.min, 0.85 * 1.76) << mode;
  }
}

TEST(ClosedLoop, FramesCarryTheGripEstimateInSrptOnly) {
  const Fixture f;
  for (const char* mode : {"delay-srpt", "smith-stanley"}) {
    RunSettings s = f.Settings(mode, 20, 1);
    s.max_time_s = 2.0;
    int frames = 0, with_grip = 0;
    FrameHook hook;
    hook.rate_hz = 10.0;
    hook.on_frame = [&](const FrameSample& sample) {
      ++frames;
      with_grip += sample.lateral_capacity.has_value() ? 1 : 0;
    };
    RunClosedLoop(f.track, f.vehicle, s, false, hook);
    EXPECT_GT(frames, 10) << mode;
    EXPECT_EQ(with_grip, std::string(mode) == "delay-srpt" ? frames : 0) << mode;
  }
}

}  // namespace
}  // namespace teleopsim::app
