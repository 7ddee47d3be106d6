// The closed loop of modes 1-6 on a short track: every mode finishes, runs are reproducible, the
// seed changes the delays, and the reset rule fires exactly when it should.
#include "app/sim/closed_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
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

TEST(ClosedLoop, EveryPaperModeFinishesTheTrack) {
  const Fixture f;
  for (const ModeInfo& m : Modes()) {
    if (m.human)
      continue;
    const RunResult r = RunClosedLoop(f.track, f.vehicle, f.Settings(m.name, 20.0, 1), false);
    EXPECT_TRUE(r.finished) << m.name;
    EXPECT_EQ(r.resets, 0) << m.name;
    EXPECT_LT(r.lap.max_cte_m, 1.5) << m.name;
    EXPECT_NEAR(r.lap.mean_speed_mps, 20.0 / units::kKmhPerMps, 0.5) << m.name;
    ASSERT_EQ(r.regions.size(), 3u);
    for (const RegionMetrics& region : r.regions)
      EXPECT_GT(region.time_s, 1.0) << m.name;
  }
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
  // after the reset B starts from its start on the centreline: a calm, normal region
  EXPECT_LT(r.regions[1].max_cte_m, 1.0);
  // and without the gust the same run has no reset at all
  EXPECT_EQ(RunClosedLoop(f.track, f.vehicle, s, false).resets, 0);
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
  EXPECT_LT(r.lap.time_s, 2.5 * static_cast<double>(r.regions.size()));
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
  const Fixture f;
  const physics::Track paper = physics::Track::Load(f.config.GetPath("track.file"));
  for (const char* mode : {"nodelay-srpt", "delay-srpt"}) {
    const RunResult r = RunClosedLoop(paper, f.vehicle, f.Settings(mode, 26, 1), false);
    EXPECT_TRUE(r.finished) << mode;
    EXPECT_EQ(r.nmpc.failed, 0) << mode;
    // the steer-rate limited double lane change: the NMPC slows down and stays close
    EXPECT_LT(r.regions[2].rms_cte_m, 0.5) << mode;
    EXPECT_LT(r.regions[2].mean_speed_mps, 26.0 / units::kKmhPerMps) << mode;
    // the grip estimate (nmpc.csv): the dry R 15 m corner of A leaves it at the dry value, the
    // mu 0.33 U-turn of G brings it near that road's ~3 m/s^2
    const GripRange a = CapacityRange(r.nmpc_solves, 0.0, r.regions[0].time_s);
    EXPECT_EQ(a.min, a.max) << mode;
    const GripRange lap = CapacityRange(r.nmpc_solves, 0.0, 1e9);
    EXPECT_EQ(a.max, lap.max) << mode;
    EXPECT_LT(lap.min, 3.5) << mode;
    EXPECT_GT(lap.min, 1.5) << mode;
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

TEST(ClosedLoop, EverySrptModeTracksTheShortTrackClosely) {
  const Fixture f;
  for (const char* mode : {"nodelay-srpt", "delay-srpt"}) {
    const RunResult r = RunClosedLoop(f.track, f.vehicle, f.Settings(mode, 20, 1), false);
    EXPECT_TRUE(r.finished) << mode;
    EXPECT_LT(r.lap.rms_cte_m, 0.3) << mode;
    EXPECT_GT(r.lap.mean_speed_mps, 0.8 * 20.0 / units::kKmhPerMps)
        << mode << ": the NMPC must not crawl";
  }
}

}  // namespace
}  // namespace teleopsim::app
