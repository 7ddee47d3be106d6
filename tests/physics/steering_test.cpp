// The steering chain of docs/design.md section 4.4: the rate- and angle-limited actuator
// (physics/steering_actuator.cpp), the track's steer-rate requirement against it
// (physics/steer_rate.cpp), and the car's Ackermann linkage and angle limit (physics/vehicle.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/environment.h"
#include "physics/steer_rate.h"
#include "physics/steering_actuator.h"
#include "physics/units.h"
#include "physics/vehicle.h"

namespace teleopsim::physics {
namespace {

using units::kDegPerRad;
using units::kRadPerDeg;

// The actuator adds at most rate * dt per step: sums of a few hundred such steps round at ~1e-13.
constexpr double kAccumulatedTol = 1e-12;  // rad
// Wheel angles are one atan of the same tangents the reference uses.
constexpr double kGeometryTol = 1e-12;  // rad

TEST(SteeringActuator, MovesAtTheRateLimitAndStopsOnTheCommand) {
  constexpr double kRate = 2.0, kDt = 0.01;  // rad/s, s: 0.02 rad a step
  for (double sign : {1.0, -1.0}) {
    SteeringActuator actuator(kRate, 10.0);
    const double command = sign * 1.0;  // 50 steps away
    for (int k = 1; k <= 49; ++k) {
      EXPECT_NEAR(actuator.Step(command, kDt), sign * kRate * kDt * k, kAccumulatedTol) << k;
    }
    // the last step covers the rest exactly and the angle stays there: no overshoot
    for (int k = 0; k < 5; ++k)
      EXPECT_NEAR(actuator.Step(command, kDt), command, 1e-15);
    // back toward zero at the same rate
    EXPECT_NEAR(actuator.Step(0.0, kDt), command - sign * kRate * kDt, kAccumulatedTol);
  }
}

TEST(SteeringActuator, ClampsTheCommandToTheAngleLimit) {
  constexpr double kRate = 2.0, kDt = 0.01, kLimit = 1.5;
  for (double sign : {1.0, -1.0}) {
    SteeringActuator actuator(kRate, kLimit);
    double largest = 0.0;
    for (int k = 0; k < 300; ++k)  // 6 s: four times the travel to the limit
      largest = std::max(largest, std::abs(actuator.Step(sign * 10.0, kDt)));
    EXPECT_NEAR(actuator.angle(), sign * kLimit, kAccumulatedTol);
    EXPECT_LE(largest, kLimit + kAccumulatedTol);
  }
  // placed beyond the limit, it returns to the limit at the rate
  SteeringActuator actuator(kRate, kLimit);
  actuator.Reset(kLimit + 0.1);
  EXPECT_NEAR(actuator.Step(kLimit + 0.1, kDt), kLimit + 0.1 - kRate * kDt, 1e-15);
  // a command inside the limit is not touched
  SteeringActuator inside(kRate, kLimit);
  for (int k = 0; k < 100; ++k)
    inside.Step(0.7, kDt);
  EXPECT_NEAR(inside.angle(), 0.7, 1e-15);
}

// On a clothoid the steering-wheel angle atan(L k(s)) * ratio changes at the rate the steer-rate
// requirement gives; the actuator follows it exactly below its limit and falls behind above it,
// so the requirement and the actuator agree on units (deg/s at the steering wheel).
TEST(SteeringActuator, FollowsTheSteerRateRequirementUpToItsLimit) {
  const SteerRateParams params;
  constexpr double kSharpness = 0.02;  // 1/m^2
  constexpr double kDt = 1e-3;
  CenterlinePoint start;
  start.sharpness = kSharpness;
  const double gradient = SteeringWheelGradient(start, params);  // deg/m, largest at k = 0
  for (double fraction : {0.95, 1.05}) {
    const double speed = fraction * params.limit_dps / gradient;  // m/s
    ASSERT_NEAR(SteerRateRequirement(gradient, speed), fraction * params.limit_dps, 1e-9);
    SteeringActuator actuator(params.limit_dps * kRadPerDeg, 1e3);
    double worst_lag = 0.0;
    for (int k = 1; k <= 200; ++k) {
      const double s = speed * kDt * k;
      const double command = std::atan(params.wheelbase_m * kSharpness * s) * params.steer_ratio;
      worst_lag = std::max(worst_lag, command - actuator.Step(command, kDt));
    }
    if (fraction < 1.0) {
      EXPECT_LT(worst_lag, 1e-12) << "below the limit the actuator is exact";
    } else {
      // the command gains ~(1.05 - 1) * 360 deg/s on the actuator: ~3.6 deg in 0.2 s, less
      // the gradient's fall with the curvature (< 1 % here)
      EXPECT_GT(worst_lag * kDegPerRad, 3.0);
    }
  }
}

TEST(SteerRate, DefaultsAreTheCarsSteering) {
  const SteerRateParams rate;
  const VehicleParams car;
  EXPECT_EQ(rate.wheelbase_m, car.wheelbase());
  EXPECT_EQ(rate.steer_ratio, car.steering.ratio);
  EXPECT_EQ(rate.limit_dps, car.steering.rate_limit_dps);
}

// Drives the actuator of a car at rest to `steer_wheel` (rad) and returns its state.
VehicleState SteerAtRest(const VehicleParams& params, double steer_wheel) {
  const Environment flat(1.0);
  Vehicle car(params, flat, 1e-3);
  car.Reset({});
  const double travel_s = std::abs(steer_wheel) / (params.steering.rate_limit_dps * kRadPerDeg);
  const int steps = static_cast<int>(std::ceil(travel_s / 1e-3)) + 20;
  for (int k = 0; k < steps; ++k)
    car.Step({steer_wheel, -params.powertrain.max_decel_mps2});
  return car.state();
}

// Full Ackermann: both front wheels point at one turn centre on the rear axle line, radius
// R = L / tan(delta) from the car's centreline (delta = steering wheel / ratio):
// tan(delta_inner) = L / (R - T / 2), tan(delta_outer) = L / (R + T / 2).
TEST(Steering, AckermannWheelsMeetOnTheRearAxleLine) {
  VehicleParams params;
  params.steering.compliance_rad_per_n = 0.0;  // the linkage alone
  const double l = params.wheelbase(), half_track = 0.5 * params.front.track_m;
  for (double road_deg : {5.0, 20.0, -20.0, 34.0}) {
    SCOPED_TRACE(road_deg);
    const double delta = road_deg * kRadPerDeg;
    const VehicleState s = SteerAtRest(params, delta * params.steering.ratio);
    ASSERT_NEAR(s.steer_wheel, delta * params.steering.ratio, kAccumulatedTol);
    const double radius = l / std::tan(delta);  // signed: left turns positive
    // the left wheel is the inner one in a left turn
    EXPECT_NEAR(s.wheel_steer[kFL], std::atan(l / (radius - half_track)), kGeometryTol);
    EXPECT_NEAR(s.wheel_steer[kFR], std::atan(l / (radius + half_track)), kGeometryTol);
    EXPECT_GT(std::abs(s.wheel_steer[delta > 0 ? kFL : kFR]),
              std::abs(s.wheel_steer[delta > 0 ? kFR : kFL]));
    EXPECT_EQ(s.wheel_steer[kRL], 0.0);
    EXPECT_EQ(s.wheel_steer[kRR], 0.0);
  }
}

TEST(Steering, ZeroAckermannIsParallelSteer) {
  VehicleParams params;
  params.steering.compliance_rad_per_n = 0.0;
  params.steering.ackermann = 0.0;
  const double delta = 20.0 * kRadPerDeg;
  const VehicleState s = SteerAtRest(params, delta * params.steering.ratio);
  EXPECT_NEAR(s.wheel_steer[kFL], delta, kAccumulatedTol / params.steering.ratio);
  EXPECT_NEAR(s.wheel_steer[kFR], delta, kAccumulatedTol / params.steering.ratio);
}

// The actuator's limit is the road-wheel limit through the ratio: 35 deg * 16 = 560 deg.
TEST(Steering, RoadWheelLimitHoldsAnyCommand) {
  const VehicleParams params;
  const double limit = params.steering.max_road_wheel_deg * kRadPerDeg * params.steering.ratio;
  for (double sign : {1.0, -1.0}) {
    const VehicleState s = SteerAtRest(params, sign * 3.0 * limit);
    EXPECT_NEAR(s.steer_wheel, sign * limit, kAccumulatedTol);
    // the centre of the linkage sits at the limit (the wheels straddle it, compliance aside)
    const double centre =
        std::atan(2.0 / (1.0 / std::tan(s.wheel_steer[kFL]) + 1.0 / std::tan(s.wheel_steer[kFR])));
    EXPECT_NEAR(centre, sign * params.steering.max_road_wheel_deg * kRadPerDeg, 1e-3);
  }
}

}  // namespace
}  // namespace teleopsim::physics
