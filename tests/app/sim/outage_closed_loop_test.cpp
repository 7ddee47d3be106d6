// A scripted downlink outage in the closed loop: the operator sees no new frame for its length,
// so the age of the frame in use (tau2) grows by about that length and falls back after it,
// while the uplink keeps delivering. No safety layer exists yet: the car drives on.
#include <gtest/gtest.h>

#include <algorithm>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/sim/closed_loop.h"

namespace teleopsim::app {
namespace {

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

// The outage: on the short track's first straight-to-curve part at 20 km/h.
constexpr double kStartS = 3.0;
constexpr double kDurationS = 1.0;
// The paper's downlink GEV truncated to [0.169, 0.300] s; frames every 1/30 s; rows every 0.01 s.
constexpr double kMinDelayS = 0.169;
constexpr double kMaxDelayS = 0.300;
constexpr double kFramePeriodS = 1.0 / 30.0;
constexpr double kRowPeriodS = 0.01;
// Before this the command in use is the primed one (tau1 0), as in closed_loop_test.
constexpr double kPrimedS = 0.5;

TEST(OutageClosedLoop, ADownlinkOutageAgesTheOperatorsFrameByItsLength) {
  const Config config = ResolveWithVehicle(BuildSchema(), std::nullopt, {});
  const physics::VehicleParams vehicle = VehicleParamsFrom(config);
  const physics::Track track = physics::Track::Load(kData / "short.toml");
  RunSettings s = RunSettingsFrom(config);
  s.mode = *FindMode("delay-lookahead");
  s.speed_kmh = 20.0;
  s.seed = 1;
  s.downlink.outages = {{.start_s = kStartS, .duration_s = kDurationS}};
  const RunResult r = RunClosedLoop(track, vehicle, s, false);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.resets, 0);

  double max_age = 0.0, t_max_age = 0.0, max_age_after = 0.0;
  for (const TimeseriesSample& row : r.timeseries) {
    if (row.t > kPrimedS) {
      EXPECT_NEAR(row.tau1, 0.060, 1e-9) << "the uplink is not in the outage, t = " << row.t;
    }
    if (row.tau2_age > max_age) {
      max_age = row.tau2_age;
      t_max_age = row.t;
    }
    if (row.t > kStartS + kDurationS + kMaxDelayS + kFramePeriodS + kRowPeriodS)
      max_age_after = std::max(max_age_after, row.tau2_age);
  }
  // The frame in use is at most the last one sent before the outage (stamp in
  // [start - 1/30, start)) until the first one sent after it (stamp >= start + duration) arrives
  // a delay later, so the largest age is at least duration + the smallest delay and at most
  // duration + the largest delay + two frame periods (+ one row, the log's sampling).
  EXPECT_GE(max_age, kDurationS + kMinDelayS);
  EXPECT_LE(max_age, kDurationS + kMaxDelayS + 2.0 * kFramePeriodS + kRowPeriodS);
  // it peaks when the first frame after the outage arrives
  EXPECT_GE(t_max_age, kStartS + kDurationS + kMinDelayS - kRowPeriodS);
  EXPECT_LE(t_max_age, kStartS + kDurationS + kMaxDelayS + kRowPeriodS);
  // after it, the age is back within the paper channel's bound: one delay + one frame period
  EXPECT_GT(max_age_after, 0.0);
  EXPECT_LE(max_age_after, kMaxDelayS + kFramePeriodS + 1e-6);
}

}  // namespace
}  // namespace teleopsim::app
