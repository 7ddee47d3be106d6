#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/disturbance_estimator.h"
#include "control/grip_limit.h"

namespace teleopsim::control {
namespace {

constexpr double kDt = 0.002;  // the plant step, s

TEST(GripLimit, KinematicBelowHalfTheCapacityAndSaturatingAtIt) {
  EXPECT_EQ(GripFactor(0.0), 1.0);
  for (double x : {0.1, 0.3, 0.5}) {
    EXPECT_GT(GripFactor(x), 0.984) << x;
    EXPECT_EQ(GripFactor(-x), GripFactor(x)) << x;
  }
  double previous = 0.0;
  for (double x = 0.1; x < 20.0; x *= 1.5) {
    const double achieved = x * GripFactor(x);  // in units of the capacity
    EXPECT_GT(achieved, previous) << x;         // more demand never achieves less
    EXPECT_LT(achieved, 1.0) << x;
    previous = achieved;
  }
  EXPECT_GT(previous, 0.999);
}

TEST(GripLimit, CapacityFromSaturationInvertsTheLimit) {
  for (double capacity : {1.5, 3.2, 9.0}) {
    for (double demand : {-12.0, -4.0, 2.0, 6.0, 15.0}) {
      const double achieved = demand * GripFactor(demand / capacity);
      EXPECT_NEAR(CapacityFromSaturation(demand, achieved), capacity, 1e-9 * capacity)
          << capacity << " " << demand;
    }
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(CapacityFromSaturation(3.0, 3.0), kInf);   // achieves what it demands
  EXPECT_EQ(CapacityFromSaturation(3.0, 3.5), kInf);   // more than kinematic: no saturation
  EXPECT_EQ(CapacityFromSaturation(3.0, -1.0), kInf);  // turning the other way: no evidence
}

// Steady measurements of a car on a circle: speed v, steering delta, and the yaw rate it gets.
struct Drive {
  double v;
  double delta;
  double yaw_rate;
};

void Hold(DisturbanceEstimator* e, const Drive& d, double seconds) {
  for (int i = 0; i < static_cast<int>(std::lround(seconds / kDt)); ++i)
    e->Update(d.v, 0.0, d.yaw_rate, d.delta, kDt);
}

// The kinematic yaw rate of the estimator's default geometry.
double KinematicYawRate(const DisturbanceEstimatorParams& p, double v, double delta) {
  const double tan_beta = p.cg_to_rear_m * std::tan(delta) / p.wheelbase_m;
  return v * std::tan(delta) / p.wheelbase_m / std::sqrt(1.0 + tan_beta * tan_beta);
}

TEST(DisturbanceEstimator, ALinearCornerKeepsTheDryCapacity) {
  const DisturbanceEstimatorParams p;
  DisturbanceEstimator e(p);
  // 26 km/h on R 15 m with the car's linear understeer and 8 % less yaw than kinematic
  const double v = 7.2;
  const double delta = 0.19;
  Hold(&e, {v, delta, 0.92 * KinematicYawRate(p, v, delta)}, 3.0);
  EXPECT_EQ(e.lateral_capacity(), p.nominal_capacity_mps2);
}

TEST(DisturbanceEstimator, ASlideLowersTheCapacityAndTheModelExplainsIt) {
  const DisturbanceEstimatorParams p;
  DisturbanceEstimator e(p);
  // full lock at 7 m/s on mu ~0.3: the car gets 2.8 m/s^2 where it steers for ~12
  const double v = 7.0;
  const double delta = 0.5;
  const double achieved = 2.8;
  Hold(&e, {v, delta, achieved / v}, 1.5);
  EXPECT_LT(e.lateral_capacity(), 4.0);
  EXPECT_GT(e.lateral_capacity(), achieved);  // never below what the road gave
  // what is left for the yaw-rate offset is a fraction of the slip the plain kinematic
  // model would have to carry (~1.3 rad/s)
  EXPECT_LT(std::abs(e.yaw_rate_offset()),
            0.25 * std::abs(achieved / v - KinematicYawRate(p, v, delta)));
  // back on the line and straight: the capacity returns, slowly
  const double low = e.lateral_capacity();
  Hold(&e, {v, 0.0, 0.0}, 1.0);
  EXPECT_GT(e.lateral_capacity(), low);
  EXPECT_LT(e.lateral_capacity(), 0.5 * (low + p.nominal_capacity_mps2));
  Hold(&e, {v, 0.0, 0.0}, 15.0);
  EXPECT_NEAR(e.lateral_capacity(), p.nominal_capacity_mps2, 0.05);
}

TEST(DisturbanceEstimator, OffMeansThePlainKinematicModel) {
  DisturbanceEstimatorParams p;
  p.estimate_capacity = false;
  DisturbanceEstimator e(p);
  Hold(&e, {7.0, 0.5, 0.4}, 3.0);
  EXPECT_EQ(e.lateral_capacity(), std::numeric_limits<double>::infinity());
  // the whole shortfall is a yaw-rate offset
  EXPECT_NEAR(e.yaw_rate_offset(), 0.4 - KinematicYawRate(p, 7.0, 0.5), 1e-3);
}

}  // namespace
}  // namespace teleopsim::control
