// The HUD's telemetry text, compared exactly. The HUD golden allows 0.5 % of its pixels to
// differ, more than a changed digit takes, so the strings the panel draws are pinned here.
#include <gtest/gtest.h>

#include <limits>
#include <ostream>
#include <vector>

#include "render/hud.h"
#include "tests/render/test_scene.h"

namespace teleopsim::render {

// gtest prints a failed comparison's items with this (found by argument-dependent lookup)
void PrintTo(const TelemetryItem& item, std::ostream* os) {
  *os << item.label << ": \"" << item.value << "\"";
}

namespace test {
namespace {

// The stadium frame's values (test_scene.cpp) formatted by hand:
//   t 12.345 s (the double just above it) rounds to "12.35 s";
//   V_ref 26 / 3.6 m/s = 26.0 km/h; speed 7.05 m/s x 3.6 = 25.38 km/h;
//   steering wheel 16 x 0.15 rad = 2.4 rad = 137.51 deg, left positive;
//   tau1 60 ms, tau2 95 ms; cte +0.3 m (left positive).
const std::vector<TelemetryItem> kStadiumTelemetry = {
    {"mode", "delay-srpt"}, {"region", "A"},        {"t", "12.35 s"},
    {"V_ref", "26.0 km/h"}, {"speed", "25.4 km/h"}, {"steer", "+137.5 deg"},
    {"tau1", "60 ms"},      {"tau2", "95 ms"},      {"cte", "+0.30 m"},
};

TEST(HudText, TelemetryOfTheStadiumFrameIsExact) {
  const std::vector<TelemetryItem> items = TelemetryItems(StadiumFrame());
  EXPECT_EQ(items, kStadiumTelemetry);
}

// Right of the line and a right turn keep their sign: a flipped sign is a different string.
TEST(HudText, NegativeValuesShowTheirSign) {
  FrameScene frame = StadiumFrame();
  frame.hud.cross_track_error_m = -0.3;
  frame.hud.steering_wheel_rad = -2.4;
  const std::vector<TelemetryItem> items = TelemetryItems(frame);
  ASSERT_EQ(items.size(), kStadiumTelemetry.size());
  EXPECT_EQ(items[5], (TelemetryItem{"steer", "-137.5 deg"}));
  EXPECT_EQ(items[8], (TelemetryItem{"cte", "-0.30 m"}));
}

// tau1 and tau2 stay apart when they differ by more than the shown resolution, either way round.
TEST(HudText, DelaysAreShownUnderTheirOwnNames) {
  FrameScene frame = StadiumFrame();
  frame.hud.tau1_s = 0.250;
  frame.hud.tau2_s = 0.012;
  const std::vector<TelemetryItem> items = TelemetryItems(frame);
  ASSERT_EQ(items.size(), kStadiumTelemetry.size());
  EXPECT_EQ(items[6], (TelemetryItem{"tau1", "250 ms"}));
  EXPECT_EQ(items[7], (TelemetryItem{"tau2", "12 ms"}));
}

// SRPT frames add the grip estimate; an infinite capacity is the estimator switched off.
TEST(HudText, GripItemFollowsTheCapacityEstimate) {
  FrameScene frame = StadiumFrame();
  frame.hud.lateral_capacity_mps2 = 2.94;
  std::vector<TelemetryItem> expected = kStadiumTelemetry;
  expected.push_back({"grip", "2.9 m/s^2"});
  EXPECT_EQ(TelemetryItems(frame), expected);
  frame.hud.lateral_capacity_mps2 = std::numeric_limits<double>::infinity();
  expected.back() = {"grip", "off"};
  EXPECT_EQ(TelemetryItems(frame), expected);
}

TEST(HudText, EmptyTextValuesShowADash) {
  FrameScene frame = StadiumFrame();
  frame.hud.mode.clear();
  frame.hud.region.clear();
  const std::vector<TelemetryItem> items = TelemetryItems(frame);
  ASSERT_EQ(items.size(), kStadiumTelemetry.size());
  EXPECT_EQ(items[0], (TelemetryItem{"mode", "-"}));
  EXPECT_EQ(items[1], (TelemetryItem{"region", "-"}));
}

}  // namespace
}  // namespace test
}  // namespace teleopsim::render
