// The SRPT vehicle controller's wiring: the steering sensor it reads, the disturbance estimate it
// hands the NMPC, and the solve cadence with the commands held in between.
#include "control/srpt_controller.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "control/grip_limit.h"

namespace teleopsim::control {
namespace {

constexpr double kDt = 0.001;  // plant step, s

// A car at 5 m/s with the steering wheel at 0.8 rad (0.05 rad at the road wheels through the
// ratio 16), the road wheels after compliance at 0.04 rad, and more yaw rate and side slip than
// the kinematic model gives for its steering: an offset the estimator must pick up.
struct Car {
  static constexpr double kSpeed = 5.0;        // m/s
  static constexpr double kSteerWheel = 0.8;   // rad
  static constexpr double kRoadWheel = 0.04;   // rad, after compliance: not what the NMPC reads
  static constexpr double kYawRate = 0.3;      // rad/s
  static constexpr double kLateralVel = 0.15;  // m/s
  physics::VehicleState State() const {
    physics::VehicleState s;
    s.p_WB = {1.0, 2.0, 0.5};
    s.yaw = 0.2;
    s.v_B = {kSpeed, kLateralVel, 0.0};
    s.omega_B = {0.0, 0.0, kYawRate};
    s.steer_wheel = kSteerWheel;
    s.road_wheel = kRoadWheel;
    return s;
  }
  Command Newest() const { return {0.0, 0.0, kSpeed, {6.0, 3.0, 0.3}}; }
};

// The estimator's offsets after n updates at constant inputs: first-order low-pass toward
// (measured - model), the model the kinematic single track at road-wheel angle delta with the
// grip limit at the dry capacity (its demand v^2 kappa = 0.46 m/s^2 is below min_demand_mps2, so
// the capacity is not re-estimated; the limit takes 6e-7 of the yaw rate there).
struct Offsets {
  double yaw_rate, lateral_velocity;
};
Offsets ExpectedOffsets(const DisturbanceEstimatorParams& p, double delta, int n) {
  const double tan_beta = p.cg_to_rear_m * std::tan(delta) / p.wheelbase_m;
  const double cos_beta = 1.0 / std::sqrt(1.0 + tan_beta * tan_beta);
  const double r_kin = Car::kSpeed * cos_beta * std::tan(delta) / p.wheelbase_m;
  const double r_model = r_kin * GripFactor(Car::kSpeed * r_kin / p.nominal_capacity_mps2);
  const double vy_kin = Car::kSpeed * tan_beta * cos_beta;
  const double alpha = kDt / (p.time_constant_s + kDt);
  const double share = 1.0 - std::pow(1.0 - alpha, n);
  return {(Car::kYawRate - r_model) * share, (Car::kLateralVel - vy_kin) * share};
}

// 1e-12: the filter's recursion against its closed form, a few dozen rounded steps
constexpr double kFilterTol = 1e-12;

TEST(SrptController, ReadsTheSteeringWheelThroughTheRatio) {
  const SrptControllerParams params;
  SrptController c(params, kDt);
  const Car car;
  ASSERT_NE(c.Step(car.State(), car.Newest()).solve, nullptr);
  // the steering sensor: the actuator's angle / ratio, not the compliant road wheels and not the
  // controller's own command
  const double delta = Car::kSteerWheel / params.steer_ratio;
  EXPECT_EQ(c.measurement().road_wheel, delta);
  EXPECT_EQ(c.measurement().speed, Car::kSpeed);
  EXPECT_EQ(c.measurement().X_WV.x, 1.0);
  EXPECT_EQ(c.measurement().X_WV.y, 2.0);
  EXPECT_EQ(c.measurement().X_WV.yaw, 0.2);
  // and the estimator is fed the same angle (one update so far)
  const Offsets one = ExpectedOffsets(params.estimator, delta, 1);
  EXPECT_NEAR(c.measurement().yaw_rate_offset, one.yaw_rate, kFilterTol);
  EXPECT_NEAR(c.measurement().lateral_velocity, one.lateral_velocity, kFilterTol);
}

TEST(SrptController, SolvesEveryIntervalAndHandsTheNmpcTheEstimate) {
  const SrptControllerParams params;
  const int steps_per_solve =
      static_cast<int>(std::lround(params.nmpc.horizon_s / params.nmpc.intervals / kDt));
  ASSERT_EQ(steps_per_solve, 20);
  const Car car;
  SrptControllerParams off_params = params;
  off_params.estimate_disturbance = false;
  SrptController on(params, kDt), off(off_params, kDt);
  double held = 0.0;
  for (int step = 0; step <= 3 * steps_per_solve; ++step) {
    const SrptController::Output out = on.Step(car.State(), car.Newest());
    const SrptController::Output out_off = off.Step(car.State(), car.Newest());
    const bool solve_step = step % steps_per_solve == 0;
    ASSERT_EQ(out.solve != nullptr, solve_step) << step;
    if (!solve_step) {
      EXPECT_EQ(out.road_wheel_cmd, held) << "held between solves, step " << step;
      continue;
    }
    held = out.road_wheel_cmd;
    // the offsets after step + 1 updates reach the NMPC as they are
    const Offsets expected = ExpectedOffsets(params.estimator, Car::kSteerWheel / 16.0, step + 1);
    EXPECT_NEAR(on.measurement().yaw_rate_offset, expected.yaw_rate, kFilterTol) << step;
    EXPECT_NEAR(on.measurement().lateral_velocity, expected.lateral_velocity, kFilterTol) << step;
    EXPECT_EQ(on.measurement().lateral_capacity, params.estimator.nominal_capacity_mps2) << step;
    // off: the plain kinematic model, no offsets, no grip limit
    EXPECT_EQ(off.measurement().yaw_rate_offset, 0.0);
    EXPECT_EQ(off.measurement().lateral_velocity, 0.0);
    EXPECT_EQ(off.measurement().lateral_capacity, std::numeric_limits<double>::infinity());
    if (step > 0) {
      // the NMPC uses the offsets: with 0.04-0.1 rad/s of extra yaw rate it steers less
      EXPECT_LT(out.road_wheel_cmd, out_off.road_wheel_cmd - 1e-4) << step;
    }
  }
  ASSERT_GT(on.measurement().yaw_rate_offset, 0.03) << "a sizeable offset by the last solve";
}

TEST(SrptController, ResetFlushesTheEstimateAndSolvesAtOnce) {
  const SrptControllerParams params;
  SrptController c(params, kDt);
  const Car car;
  for (int step = 0; step < 30; ++step)
    c.Step(car.State(), car.Newest());
  c.Reset();
  const SrptController::Output out = c.Step(car.State(), car.Newest());
  ASSERT_NE(out.solve, nullptr) << "the first step after a reset solves";
  const Offsets one = ExpectedOffsets(params.estimator, Car::kSteerWheel / 16.0, 1);
  EXPECT_NEAR(c.measurement().yaw_rate_offset, one.yaw_rate, kFilterTol);
}

}  // namespace
}  // namespace teleopsim::control
