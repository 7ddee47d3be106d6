// The aerodynamic loads against the coefficient table of docs/design.md sections 4.6 and 4.8:
// F = 0.5 rho A c v_r^2 and M = 0.5 rho A l c_m v_r^2, the coefficients read from the table at
// the relative-wind angle (linear between the nodes, mirrored for air from behind).
#include "physics/aero.h"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/units.h"

namespace teleopsim::physics {
namespace {

using units::kRadPerDeg;

// The loads are one product of the table value and the dynamic pressure: relative to q A, only
// rounding separates them from the formula.
constexpr double kRelTol = 1e-12;

// Air velocity relative to the car, in B, for air arriving at `speed` from `angle_deg` (0 head-on,
// positive from the left, 180 from behind).
Eigen::Vector3d AirFrom(double speed, double angle_deg) {
  const double a = angle_deg * kRadPerDeg;
  return {-speed * std::cos(a), -speed * std::sin(a), 0.0};
}

double DynamicPressureArea(const AeroParams& p, double speed) {
  return 0.5 * p.air_density * p.frontal_area_m2 * speed * speed;
}

// drag, side, yaw and roll coefficients the formula expects, one table node or two averaged
struct Coefficients {
  double drag, side, yaw, roll;
};
Coefficients Node(const AeroParams& p, int i) {
  return {p.c_drag[i], p.c_side[i], p.c_yaw[i], p.c_roll[i]};
}
Coefficients Midpoint(const AeroParams& p, int i) {
  const Coefficients a = Node(p, i), b = Node(p, i + 1);
  return {0.5 * (a.drag + b.drag), 0.5 * (a.side + b.side), 0.5 * (a.yaw + b.yaw),
          0.5 * (a.roll + b.roll)};
}

// air from the left (side > 0): pushed toward -y, nose turned toward -y, the right side lowered
void ExpectLoadsFromTheLeft(const AeroLoads& loads, const AeroParams& p, double speed,
                            const Coefficients& c, double fore) {
  const double qa = DynamicPressureArea(p, speed);
  const double tol = kRelTol * qa * p.ref_length_m;
  EXPECT_NEAR(loads.force_B.x(), -fore * qa * c.drag, tol);
  EXPECT_NEAR(loads.force_B.y(), -qa * c.side, tol);
  EXPECT_NEAR(loads.force_B.z(), 0.0, tol);
  EXPECT_NEAR(loads.moment_B.x(), qa * p.ref_length_m * c.roll, tol);
  EXPECT_NEAR(loads.moment_B.y(), 0.0, tol);
  EXPECT_NEAR(loads.moment_B.z(), -qa * p.ref_length_m * c.yaw, tol);
  EXPECT_NEAR(loads.relative_speed, speed, kRelTol * speed);
}

TEST(Aero, DragIsHalfRhoCdAVSquaredHeadOn) {
  const AeroParams p;
  for (double v : {5.0, 100.0 / 3.6, 40.0}) {
    const AeroLoads loads = ComputeAero(p, Eigen::Vector3d(-v, 0.0, 0.0));
    const double drag = 0.5 * p.air_density * p.c_drag[0] * p.frontal_area_m2 * v * v;
    EXPECT_NEAR(loads.force_B.x(), -drag, kRelTol * drag) << v;
    EXPECT_EQ(loads.force_B.y(), 0.0) << v;
    EXPECT_EQ(loads.moment_B.z(), 0.0) << v;
    EXPECT_EQ(loads.relative_angle, 0.0) << v;
  }
  // 100 km/h: 0.5 * 1.2 * 0.30 * 2.2 * 27.78^2 = 305.6 N, the coast-down figure of section 4.8
  EXPECT_NEAR(-ComputeAero(p, Eigen::Vector3d(-100.0 / 3.6, 0, 0)).force_B.x(), 305.6, 0.05);
}

TEST(Aero, LoadsAtEveryTableAngleFromTheLeft) {
  const AeroParams p;
  constexpr double kSpeed = 21.2;  // m/s, the 7 m/s car in a 20 m/s crosswind of section 4.8
  for (int i = 0; i < AeroParams::kTable; ++i) {
    SCOPED_TRACE(p.angle_deg[i]);
    const AeroLoads loads = ComputeAero(p, AirFrom(kSpeed, p.angle_deg[i]));
    EXPECT_NEAR(loads.relative_angle, p.angle_deg[i] * kRadPerDeg, 1e-12);
    ExpectLoadsFromTheLeft(loads, p, kSpeed, Node(p, i), 1.0);
  }
}

TEST(Aero, LinearBetweenTheNodes) {
  const AeroParams p;
  for (int i = 0; i + 1 < AeroParams::kTable; ++i) {
    const double angle = 0.5 * (p.angle_deg[i] + p.angle_deg[i + 1]);
    SCOPED_TRACE(angle);
    ExpectLoadsFromTheLeft(ComputeAero(p, AirFrom(15.0, angle)), p, 15.0, Midpoint(p, i), 1.0);
  }
}

TEST(Aero, AirFromTheRightMirrorsTheSideLoads) {
  const AeroParams p;
  for (double angle : {10.0, 35.0, 71.0}) {
    const AeroLoads left = ComputeAero(p, AirFrom(20.0, angle));
    const AeroLoads right = ComputeAero(p, AirFrom(20.0, -angle));
    EXPECT_EQ(right.force_B.x(), left.force_B.x()) << angle;
    EXPECT_EQ(right.force_B.y(), -left.force_B.y()) << angle;
    EXPECT_EQ(right.moment_B.x(), -left.moment_B.x()) << angle;
    EXPECT_EQ(right.moment_B.z(), -left.moment_B.z()) << angle;
    EXPECT_GT(right.force_B.y(), 0.0) << angle;
    EXPECT_NEAR(right.relative_angle, -angle * kRadPerDeg, 1e-12) << angle;
  }
}

TEST(Aero, AirFromBehindUsesTheMirroredAngleAndPushesForward) {
  const AeroParams p;
  // 150 deg from the left reads the 30 deg node; 130 deg reads midway between 40 and 60 deg
  ExpectLoadsFromTheLeft(ComputeAero(p, AirFrom(12.0, 150.0)), p, 12.0, Node(p, 5), -1.0);
  ExpectLoadsFromTheLeft(ComputeAero(p, AirFrom(12.0, 130.0)), p, 12.0, Midpoint(p, 6), -1.0);
}

TEST(Aero, LoadsScaleWithTheParameters) {
  AeroParams p;
  const Eigen::Vector3d air = AirFrom(18.0, 20.0);
  const AeroLoads base = ComputeAero(p, air);
  p.air_density *= 2.0;
  p.frontal_area_m2 *= 1.5;
  p.ref_length_m *= 0.5;
  const AeroLoads scaled = ComputeAero(p, air);
  EXPECT_NEAR(scaled.force_B.x(), 3.0 * base.force_B.x(), 1e-9);
  EXPECT_NEAR(scaled.force_B.y(), 3.0 * base.force_B.y(), 1e-9);
  EXPECT_NEAR(scaled.moment_B.z(), 1.5 * base.moment_B.z(), 1e-9);
  EXPECT_NEAR(scaled.moment_B.x(), 1.5 * base.moment_B.x(), 1e-9);
}

TEST(Aero, StillAirHasNoLoads) {
  const AeroLoads loads = ComputeAero(AeroParams{}, Eigen::Vector3d::Zero());
  EXPECT_EQ(loads.force_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(loads.moment_B, Eigen::Vector3d::Zero());
  EXPECT_EQ(loads.relative_speed, 0.0);
}

}  // namespace
}  // namespace teleopsim::physics
