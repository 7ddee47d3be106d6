// The person's steering value as a road-wheel command and as the look-ahead outline of eq. (6).
#include "control/human_operator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace teleopsim::control {
namespace {

const HumanOperatorParams kParams{.max_road_wheel_rad = 0.6, .wheelbase_m = 2.7};

TEST(HumanOperator, RoadWheelIsTheClampedShareOfTheSteeringLock) {
  const HumanOperator person(kParams);
  EXPECT_DOUBLE_EQ(person.RoadWheel(0.5), 0.3);
  EXPECT_DOUBLE_EQ(person.RoadWheel(-2.0), -0.6);
  EXPECT_DOUBLE_EQ(person.Curvature(1.0), std::tan(0.6) / 2.7);
}

TEST(HumanOperator, CentredStickPutsTheOutlineStraightAhead) {
  const HumanOperator person(kParams);
  const Pose2 X_WC{3.0, -1.0, std::numbers::pi / 2};
  const Pose2 r = person.ReferencePose(X_WC, 7.5, 0.0);
  EXPECT_NEAR(r.x, 3.0, 1e-12);
  EXPECT_NEAR(r.y, 6.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.yaw, X_WC.yaw);
}

TEST(HumanOperator, OutlineIsTheEndOfTheSteeredArc) {
  const HumanOperator person(kParams);
  const Pose2 X_WC{1.0, 2.0, 0.3};
  for (const double u : {-1.0, -0.2, 0.05, 0.7}) {
    const double kappa = person.Curvature(u);
    const double length = 9.0;
    const Pose2 r = person.ReferencePose(X_WC, length, u);
    // on the circle of radius 1/kappa whose centre is beside C', at the arc angle kappa L
    const double cx = X_WC.x - std::sin(X_WC.yaw) / kappa;
    const double cy = X_WC.y + std::cos(X_WC.yaw) / kappa;
    EXPECT_NEAR(std::hypot(r.x - cx, r.y - cy), 1.0 / std::abs(kappa), 1e-9) << u;
    EXPECT_NEAR(r.yaw - X_WC.yaw, kappa * length, 1e-12) << u;
    // left of the heading for a left (positive) steer
    const double left = -std::sin(X_WC.yaw) * (r.x - X_WC.x) + std::cos(X_WC.yaw) * (r.y - X_WC.y);
    EXPECT_GT(left * u, 0.0) << u;
  }
}

}  // namespace
}  // namespace teleopsim::control
