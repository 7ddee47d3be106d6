// The reference-pose decider on a straight track at an angle: the look-ahead distance of the
// paper, the reference on the centreline ahead of the closest point, and past the end the
// reference running on along the last heading.
#include "control/reference_pose_decider.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace teleopsim::control {
namespace {

// the centreline is exact on a straight; projection and sampling leave rounding only
constexpr double kTol = 1e-9;  // m, rad

constexpr double kHeading = 0.7;  // rad, the track's direction in W
constexpr double kLength = 50.0;  // m
constexpr double kHorizon = 1.0;  // dt_H, s
constexpr double kLf = 1.3;       // CG to front axle, m

physics::Track StraightAtAnAngle() {
  physics::TrackDef def;
  def.name = "straight";
  def.start_x_m = 3.0;
  def.start_y_m = -2.0;
  def.start_heading_rad = kHeading;
  def.regions = {"A"};
  physics::SegmentDef seg;
  seg.region = "A";
  seg.length_m = kLength;
  def.segments = {seg};
  return physics::Track(def);
}

// the point at arc length s of the line (also past its end), offset `left` to its left
Pose2 OnLine(double s, double left, double yaw = kHeading) {
  return {3.0 + s * std::cos(kHeading) - left * std::sin(kHeading),
          -2.0 + s * std::sin(kHeading) + left * std::cos(kHeading), yaw};
}

void ExpectPose(const Pose2& actual, const Pose2& expected) {
  EXPECT_NEAR(actual.x, expected.x, kTol);
  EXPECT_NEAR(actual.y, expected.y, kTol);
  EXPECT_NEAR(actual.yaw, expected.yaw, kTol);
}

TEST(ReferencePoseDecider, LookaheadDistanceIsVTauPlusTheLargerOfVdtHAndLf) {
  const ReferencePoseDecider d(kHorizon, kLf);
  // paper: L_ind = Vx tau + max(Vx dt_H, lF)
  EXPECT_NEAR(d.LookaheadDistance(10.0, 0.3), 10.0 * 0.3 + 10.0 * kHorizon, 1e-12);
  EXPECT_NEAR(d.LookaheadDistance(1.0, 0.3), 1.0 * 0.3 + kLf, 1e-12) << "a crawl: lF";
  EXPECT_NEAR(d.LookaheadDistance(-2.0, 0.3), kLf, 1e-12) << "reversing counts as standing";
}

TEST(ReferencePoseDecider, TheReferenceIsOnTheCentrelineAheadOfTheClosestPoint) {
  const physics::Track track = StraightAtAnAngle();
  ReferencePoseDecider d(kHorizon, kLf);
  // the car 1.2 m left of the line at s = 10, yawed off it: the reference ignores both
  const Pose2 reference = d.Decide(track, OnLine(10.0, 1.2, kHeading + 0.3), 8.0, 0.25);
  ExpectPose(reference, OnLine(10.0 + d.LookaheadDistance(8.0, 0.25), 0.0));
}

TEST(ReferencePoseDecider, PastTheEndTheReferenceRunsOnAlongTheLastHeading) {
  const physics::Track track = StraightAtAnAngle();
  ReferencePoseDecider d(kHorizon, kLf);
  d.Reset(40.0);
  // 10.5 m of look-ahead from s = 45: 5.5 m past the end, along the track's heading (not the
  // car's), never held at the end
  const Pose2 car = OnLine(45.0, -0.5, kHeading - 0.2);
  const double ahead = d.LookaheadDistance(10.0, 0.05);
  ASSERT_GT(45.0 + ahead, kLength + 5.0);
  ExpectPose(d.Decide(track, car, 10.0, 0.05), OnLine(45.0 + ahead, 0.0));
  // the car itself past the end: still ahead of it
  ExpectPose(d.Decide(track, OnLine(kLength + 2.0, 0.0), 10.0, 0.05), OnLine(kLength + ahead, 0.0));
}

}  // namespace
}  // namespace teleopsim::control
