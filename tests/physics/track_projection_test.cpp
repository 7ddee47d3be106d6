// Projection of world points to track coordinates: round trips, agreement with brute force, and
// the self-approaching cases where a hint must keep the answer on the part the car is on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "physics/track.h"

namespace teleopsim::physics {
namespace {

// Newton on the exact curve converges to round-off; measured errors < 1e-10 m.
constexpr double kArcLengthTolerance = 1e-7;  // m
constexpr double kLateralTolerance = 1e-7;    // m
const std::filesystem::path kAssets = TELEOPSIM_ASSET_DIR;
const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

Eigen::Vector2d Offset(const CenterlinePoint& p, double lateral) {
  return p.p_W + lateral * Eigen::Vector2d(-std::sin(p.heading), std::cos(p.heading));
}

TEST(TrackProjection, RoundTripOverThePaperTrack) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> s_dist(0.5, track.length() - 0.5);
  std::uniform_real_distribution<double> d_dist(-3.0, 3.0);
  std::uniform_real_distribution<double> yaw_dist(-0.5, 0.5);
  for (int i = 0; i < 3000; ++i) {
    const double s = s_dist(rng);
    const double d = d_dist(rng);
    const double yaw_err = yaw_dist(rng);
    const CenterlinePoint c = track.At(s);
    const Eigen::Vector2d p = Offset(c, d);
    for (const TrackProjection& proj : {track.Project(p, c.heading + yaw_err),
                                        track.ProjectNear(p, c.heading + yaw_err, s - 1.0)}) {
      ASSERT_NEAR(proj.s, s, kArcLengthTolerance) << "s " << s << " d " << d;
      ASSERT_NEAR(proj.lateral_m, d, kLateralTolerance) << "s " << s << " d " << d;
      ASSERT_NEAR(proj.heading_error, yaw_err, 1e-9);
      ASSERT_EQ(proj.segment, track.SegmentAt(s));
    }
  }
}

TEST(TrackProjection, GridSearchEqualsBruteForce) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(-40.0, 200.0), y(-40.0, 220.0);
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector2d p(x(rng), y(rng));
    double best = 1e300;
    for (double s = 0.0; s <= track.length(); s += 0.02) {
      best = std::min(best, (track.At(s).p_W - p).norm());
    }
    const TrackProjection proj = track.Project(p, 0.0);
    // brute force samples every 2 cm: its distance is within ~1e-4 m of the true minimum
    ASSERT_NEAR((track.At(proj.s).p_W - p).norm(), best, 2e-4) << p.transpose();
  }
}

TEST(TrackProjection, HintKeepsTheLegOfAHairpin) {
  const Track track = Track::Load(kData / "hairpin.toml");
  // the legs are ~3.2 m apart: 2 m to the left of the outbound leg is nearer the return leg
  const CenterlinePoint out = track.At(20.0);
  const Eigen::Vector2d p = Offset(out, 2.0);
  const TrackProjection global = track.Project(p, out.heading);
  EXPECT_GT(global.s, 46.0) << "without a hint the return leg is the closest";
  const TrackProjection tracked = track.ProjectNear(p, out.heading, 19.8);
  EXPECT_NEAR(tracked.s, 20.0, kArcLengthTolerance);
  EXPECT_NEAR(tracked.lateral_m, 2.0, kLateralTolerance);
  EXPECT_NEAR(tracked.heading_error, 0.0, 1e-9);
  // a car driving along the outbound leg at 2 m offset stays on it all the way
  double hint = 0.5;
  for (double s = 0.5; s < 39.0; s += 0.1) {
    const TrackProjection proj = track.ProjectNear(Offset(track.At(s), 2.0), out.heading, hint);
    ASSERT_NEAR(proj.s, s, kArcLengthTolerance);
    hint = proj.s;
  }
}

TEST(TrackProjection, HintKeepsTheBranchThroughAFigureEightCrossing) {
  const Track track = Track::Load(kAssets / "tracks/figure8.toml");
  // find the crossing: two samples far apart along the track but close in space
  double s1 = 0.0, s2 = 0.0, best = 1e9;
  const auto& samples = track.samples();
  for (std::size_t i = 0; i < samples.size(); i += 2) {
    for (std::size_t j = i + 400; j < samples.size(); j += 2) {
      const double d = (samples[i].p_W - samples[j].p_W).norm();
      if (d < best) {
        best = d;
        s1 = samples[i].s;
        s2 = samples[j].s;
      }
    }
  }
  ASSERT_LT(best, 0.2) << "figure8 must cross itself";
  const Eigen::Vector2d p = track.At(s1).p_W;
  const TrackProjection first = track.ProjectNear(p, track.At(s1).heading, s1 - 0.5);
  const TrackProjection second = track.ProjectNear(p, track.At(s2).heading, s2 - 0.5);
  EXPECT_NEAR(first.s, s1, 0.2);
  EXPECT_NEAR(second.s, s2, 0.2);
  EXPECT_NEAR(first.heading_error, 0.0, 1e-3);
  EXPECT_NEAR(second.heading_error, 0.0, 1e-3);
}

TEST(TrackProjection, StaleHintFallsBackToTheGlobalSearch) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  const CenterlinePoint c = track.At(300.0);
  const TrackProjection proj = track.ProjectNear(Offset(c, 0.5), c.heading, 10.0);
  EXPECT_NEAR(proj.s, 300.0, kArcLengthTolerance);
}

TEST(TrackProjection, LookupsByWorldPoint) {
  const Track track = Track::Load(kAssets / "tracks/paper.toml");
  for (const TrackRegion& r : track.regions()) {
    const double s_mid = 0.5 * (r.s_start + r.s_end);
    const TrackProjection proj = track.Project(Offset(track.At(s_mid), 1.0), 0.0);
    EXPECT_EQ(track.regions()[track.RegionAt(proj.s)].name, r.name);
    EXPECT_DOUBLE_EQ(track.MuAt(proj.s), track.MuAt(s_mid));
  }
}

}  // namespace
}  // namespace teleopsim::physics
