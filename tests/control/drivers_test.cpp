// The driver equations on hand-computed cases, and the gains tables.
#include "control/drivers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "control/gains_table.h"

namespace teleopsim::control {
namespace {

constexpr double kTolerance = 1e-9;  // the equations are evaluated exactly on a straight track

physics::Track Straight() {
  physics::TrackDef def;
  def.name = "straight";
  def.regions = {"A"};
  physics::SegmentDef seg;
  seg.region = "A";
  seg.length_m = 100.0;
  def.segments = {seg};
  return physics::Track(def);
}

TEST(LookaheadDriver, SteersAgainstTheLookaheadPointsOffset) {
  const physics::Track track = Straight();
  LookaheadDriver driver(0.9, 0.6);
  // 10 m/s: the look-ahead point is 9 m ahead along the heading
  EXPECT_NEAR(driver.Steer(track, {10.0, 1.0, 0.0}, 10.0, 0.05), -0.05 * 1.0, kTolerance);
  const double lateral = 1.0 + 9.0 * std::sin(0.1);
  EXPECT_NEAR(driver.Steer(track, {10.0, 1.0, 0.1}, 10.0, 0.05), -0.05 * lateral, kTolerance);
  // right of the path: steer left; saturates at the road-wheel limit
  EXPECT_NEAR(driver.Steer(track, {10.0, -2.0, 0.0}, 10.0, 0.05), 0.1, kTolerance);
  EXPECT_NEAR(driver.Steer(track, {10.0, -2.0, 0.0}, 10.0, 1.0), 0.6, kTolerance);
}

TEST(StanleyDriver, HeadingAndFrontAxleTerms) {
  const physics::Track track = Straight();
  StanleyDriver driver(1.3, 0.6);
  const double y_front = 0.5 + 1.3 * std::sin(0.1);
  EXPECT_NEAR(driver.Steer(track, {10.0, 0.5, 0.1}, 10.0, 2.0),
              -0.1 - std::atan(2.0 * y_front / 10.0), kTolerance);
  // on the path and aligned: straight ahead
  EXPECT_NEAR(driver.Steer(track, {20.0, 0.0, 0.0}, 10.0, 2.0), 0.0, kTolerance);
  // saturated, and the speed floor keeps a crawling car from full lock on a small error
  EXPECT_NEAR(driver.Steer(track, {30.0, -3.0, -0.5}, 10.0, 5.0), 0.6, kTolerance);
  EXPECT_NEAR(driver.Steer(track, {40.0, -0.01, 0.0}, 0.0, 1.0),
              std::atan(0.01 / StanleyDriver::kMinSpeed), kTolerance);
}

TEST(GainsTable, InterpolatesAndHoldsOutside) {
  const GainsTable t("lookahead", "k1", {14, 18, 26}, {0.2, 0.1, 0.05});
  EXPECT_DOUBLE_EQ(t.At(10.0), 0.2);
  EXPECT_DOUBLE_EQ(t.At(14.0), 0.2);
  EXPECT_NEAR(t.At(16.0), 0.15, 1e-12);
  EXPECT_NEAR(t.At(22.0), 0.075, 1e-12);
  EXPECT_DOUBLE_EQ(t.At(30.0), 0.05);
}

// A fresh directory of this process (mkdtemp): two checkouts or builds running the test at once
// never share it.
std::filesystem::path ScratchDir() {
  std::string pattern = (std::filesystem::path(testing::TempDir()) / "gains_XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw std::runtime_error("mkdtemp " + pattern);
  return pattern;
}

TEST(GainsTable, RoundTripsAndRejectsBadFiles) {
  const std::filesystem::path dir = ScratchDir();
  const GainsTable t("stanley", "k", {14, 26}, {1.5, 0.75});
  std::ofstream(dir / "ok.toml") << t.ToToml("test");
  const GainsTable back = GainsTable::Load(dir / "ok.toml");
  EXPECT_EQ(back.speeds_kmh(), t.speeds_kmh());
  EXPECT_EQ(back.gains(), t.gains());
  const std::pair<const char*, const char*> bad[] = {
      {"driver = \"x\"\ngain = \"k\"\nspeeds_kmh = [14, 12]\ngains = [1, 2]\n", "must increase"},
      {"driver = \"x\"\ngain = \"k\"\nspeeds_kmh = [14]\ngains = [1, 2]\n", "same length"},
      {"driver = \"x\"\ngain = \"k\"\nspeeds_kmh = [14]\ngains = [-1]\n", "> 0"},
      {"driver = \"x\"\ngain = \"k\"\nspeeds_kmh = [14]\ngains = [1]\nextra = 1\n", "unknown key"},
  };
  for (const auto& [text, message] : bad) {
    std::ofstream(dir / "bad.toml") << text;
    try {
      GainsTable::Load(dir / "bad.toml");
      ADD_FAILURE() << "loaded: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.toml"), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace teleopsim::control
