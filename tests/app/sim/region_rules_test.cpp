// The region rules on a synthetic drive along the short track: a reset is counted wherever it
// happens, the last region's thresholds are checked on arrival, and a car lost in the last region
// has not finished (issue 16, defect 0); the heading-error threshold resets like the cte one.
#include "app/sim/region_rules.h"

#include <gtest/gtest.h>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "physics/units.h"

namespace teleopsim::app {
namespace {

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;
constexpr double kDt = 0.01;  // s per synthetic step

struct Drive {
  physics::Track track = physics::Track::Load(kData / "short.toml");
  RunSettings settings = RunSettingsFrom(ResolveWithVehicle(BuildSchema(), std::nullopt, {}));
  RegionRules rules{track, settings};
  double t = 0.0;

  // one step at arc length s, lateral offset cte and heading error (rad)
  RegionRules::Verdict At(double s, double cte, double heading_error = 0.0) {
    t += kDt;
    return rules.Check({.s = s, .lateral_m = cte, .heading_error = heading_error, .segment = 0}, t,
                       5.0, kDt);
  }
  // steps of 0.05 m from s0 to s1 at offset cte; the last verdict
  RegionRules::Verdict Along(double s0, double s1, double cte) {
    RegionRules::Verdict v;
    for (double s = s0; s <= s1 && !v.over; s += 0.05) {
      v = At(s, cte);
      if (v.restart_s)
        return v;
    }
    return v;
  }
  double RegionStart(int r) const { return track.regions()[r].s_start; }
};

TEST(RegionRules, ACleanDriveFinishesWithoutResets) {
  Drive d;
  const RegionRules::Verdict v = d.Along(0.0, d.track.length(), 0.3);
  EXPECT_TRUE(v.over);
  EXPECT_TRUE(v.finished);
  EXPECT_EQ(d.rules.resets(), 0);
  for (const RegionMetrics& m : d.rules.Regions())
    EXPECT_FALSE(m.reset) << m.region;
  EXPECT_FALSE(d.rules.Lap().reset);
  EXPECT_NEAR(d.rules.Lap().max_cte_m, 0.3, 1e-12);
}

TEST(RegionRules, AMiddleRegionPastTheThresholdRestartsAtTheNextStart) {
  Drive d;
  d.Along(0.0, d.RegionStart(1) + 1.0, 0.0);
  const RegionRules::Verdict wide = d.Along(d.RegionStart(1) + 1.05, d.RegionStart(2) + 0.5, 3.0);
  ASSERT_TRUE(wide.restart_s.has_value());
  EXPECT_DOUBLE_EQ(*wide.restart_s, d.RegionStart(2));
  EXPECT_FALSE(wide.over);
  EXPECT_EQ(d.rules.resets(), 1);
  const RegionRules::Verdict end = d.Along(d.RegionStart(2), d.track.length(), 0.0);
  EXPECT_TRUE(end.finished);
  EXPECT_EQ(d.rules.resets(), 1);
  EXPECT_TRUE(d.rules.Regions()[1].reset);
  EXPECT_FALSE(d.rules.Regions()[2].reset);
  EXPECT_TRUE(d.rules.Lap().reset);
}

TEST(RegionRules, TheLastRegionsThresholdIsCheckedOnArrival) {
  Drive d;
  d.Along(0.0, d.RegionStart(2) + 1.0, 0.0);
  // 3 m wide in C (past reset.cte_m = 2.5 m, short of lost_cte_m = 8 m), then back on the line
  d.Along(d.RegionStart(2) + 1.05, d.RegionStart(2) + 3.0, 3.0);
  const RegionRules::Verdict end = d.Along(d.RegionStart(2) + 3.05, d.track.length(), 0.0);
  EXPECT_TRUE(end.over);
  EXPECT_TRUE(end.finished) << "the car did reach the end";
  EXPECT_EQ(d.rules.resets(), 1);
  EXPECT_TRUE(d.rules.Regions()[2].reset);
  EXPECT_TRUE(d.rules.Lap().reset);
}

TEST(RegionRules, AHeadingErrorPastTheThresholdResetsTheRegion) {
  // one step in B pointing 1 deg past reset.heading_deg (on the line): B ends in a reset when
  // the car leaves it; 1 deg short of the threshold it does not, in B or in the last region C
  for (const double margin_deg : {1.0, -1.0}) {
    Drive d;
    const double heading = (d.settings.reset_heading_deg + margin_deg) * units::kRadPerDeg;
    d.Along(0.0, d.RegionStart(1) + 1.0, 0.0);
    d.At(d.RegionStart(1) + 1.05, 0.0, -heading);  // either sign counts
    const RegionRules::Verdict leave = d.Along(d.RegionStart(1) + 1.1, d.RegionStart(2) + 0.5, 0.0);
    const bool past = margin_deg > 0.0;
    EXPECT_EQ(leave.restart_s.has_value(), past) << margin_deg;
    EXPECT_EQ(d.rules.resets(), past ? 1 : 0) << margin_deg;
    EXPECT_EQ(d.rules.Regions()[1].reset, past) << margin_deg;
    EXPECT_NEAR(d.rules.Regions()[1].max_heading_err_rad, heading, 1e-12) << margin_deg;
    // the last region: its heading threshold is checked on arrival
    d.Along(d.RegionStart(2) + 0.55, d.RegionStart(2) + 1.0, 0.0);
    d.At(d.RegionStart(2) + 1.05, 0.0, heading);
    const RegionRules::Verdict end = d.Along(d.RegionStart(2) + 1.1, d.track.length(), 0.0);
    EXPECT_TRUE(end.finished) << margin_deg;
    EXPECT_EQ(d.rules.Regions()[2].reset, past) << margin_deg;
    EXPECT_EQ(d.rules.resets(), past ? 2 : 0) << margin_deg;
  }
}

TEST(RegionRules, ACarLostInTheLastRegionIsCountedAndNotFinished) {
  Drive d;
  d.Along(0.0, d.RegionStart(2) + 1.0, 0.0);
  const RegionRules::Verdict lost = d.At(d.RegionStart(2) + 1.05, 9.0);
  EXPECT_TRUE(lost.over);
  EXPECT_FALSE(lost.finished);
  EXPECT_FALSE(lost.restart_s.has_value());
  EXPECT_EQ(d.rules.resets(), 1);
  EXPECT_TRUE(d.rules.Regions()[2].reset);
  EXPECT_TRUE(d.rules.Lap().reset);
  // the losing step counts nowhere: the max is the last step on the line
  EXPECT_DOUBLE_EQ(d.rules.Regions()[2].max_cte_m, 0.0);
}

TEST(RegionRules, ACarStalledInTheLastRegionIsLost) {
  Drive d;
  d.Along(0.0, d.RegionStart(2) + 1.0, 0.0);
  const double t0 = d.t;
  RegionRules::Verdict v;
  for (int k = 0; k < 20000 && !v.over; ++k)
    v = d.At(d.RegionStart(2) + 1.0, 0.1);
  EXPECT_TRUE(v.over);
  EXPECT_FALSE(v.finished);
  EXPECT_EQ(d.rules.resets(), 1);
  EXPECT_NEAR(d.t - t0, d.settings.stall_time_s, 2 * kDt) << "lost after the stall time";
}

}  // namespace
}  // namespace teleopsim::app
