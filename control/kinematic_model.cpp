#include "control/kinematic_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace teleopsim::control {
namespace {

double RateLimited(double from, double to, double max_change) {
  return from + std::clamp(to - from, -max_change, max_change);
}

struct SteerGeometry {
  double slip = 0.0;       // beta, rad
  double curvature = 0.0;  // of the CG path, yaw' / v, 1/m
};

SteerGeometry Geometry(const KinematicModelParams& params, double road_wheel) {
  const double tan_delta = std::tan(road_wheel);
  const double slip = std::atan(params.cg_to_rear_m * tan_delta / params.wheelbase_m);
  return {slip, std::cos(slip) * tan_delta / params.wheelbase_m};
}

// Duration of the saturated (constant-acceleration) phase of v' = clamp(k (v_ref - v), -max_decel,
// max_accel) from v, capped at dt, s.
double SaturatedDuration(const KinematicModelParams& params, double v, double v_ref, double dt) {
  const double k = params.speed_gain;
  const double error = v_ref - v;
  if (k <= 0.0) {
    return dt;
  }
  if (k * error > params.max_accel_mps2) {
    return params.max_accel_mps2 > 0.0
               ? std::min(dt, (error - params.max_accel_mps2 / k) / params.max_accel_mps2)
               : dt;
  }
  if (k * error < -params.max_decel_mps2) {
    return params.max_decel_mps2 > 0.0
               ? std::min(dt, (-error - params.max_decel_mps2 / k) / params.max_decel_mps2)
               : dt;
  }
  return 0.0;
}

// Exact speed after dt: the saturated phase, then the exponential approach to v_ref.
double AdvanceSpeed(const KinematicModelParams& params, double v, double v_ref, double dt) {
  const double k = params.speed_gain;
  if (k <= 0.0) {
    return v;
  }
  const double saturated = SaturatedDuration(params, v, v_ref, dt);
  const double accel = v_ref > v ? params.max_accel_mps2 : -params.max_decel_mps2;
  const double v1 = saturated > 0.0 ? v + accel * saturated : v;
  return v_ref - (v_ref - v1) * std::exp(-k * (dt - saturated));
}

// Integrates the pose by Simpson's rule on the exact speed and steer (yaw rate and velocity at 0,
// dt / 2 and dt); the yaw at dt / 2 integrates the quadratic through the three yaw rates.
void SmoothStep(const KinematicModelParams& params, double target, double v_ref, double dt,
                KinematicState* state) {
  const double rate = RoadWheelRateLimit(params);
  const double delta0 = state->road_wheel;
  const double delta_mid = RateLimited(delta0, target, rate * 0.5 * dt);
  const double delta1 = RateLimited(delta0, target, rate * dt);
  const double v0 = state->speed;
  const double v_mid = AdvanceSpeed(params, v0, v_ref, 0.5 * dt);
  const double v1 = AdvanceSpeed(params, v0, v_ref, dt);

  const SteerGeometry g0 = Geometry(params, delta0);
  const SteerGeometry g_mid = Geometry(params, delta_mid);
  const SteerGeometry g1 = Geometry(params, delta1);
  const double r0 = v0 * g0.curvature;
  const double r_mid = v_mid * g_mid.curvature;
  const double r1 = v1 * g1.curvature;
  const double yaw0 = state->X_WV.yaw;
  const double yaw_mid = yaw0 + dt / 24.0 * (5.0 * r0 + 8.0 * r_mid - r1);
  const double yaw1 = yaw0 + dt / 6.0 * (r0 + 4.0 * r_mid + r1);
  const double course0 = yaw0 + g0.slip;
  const double course_mid = yaw_mid + g_mid.slip;
  const double course1 = yaw1 + g1.slip;
  state->X_WV.x +=
      dt / 6.0 *
      (v0 * std::cos(course0) + 4.0 * v_mid * std::cos(course_mid) + v1 * std::cos(course1));
  state->X_WV.y +=
      dt / 6.0 *
      (v0 * std::sin(course0) + 4.0 * v_mid * std::sin(course_mid) + v1 * std::sin(course1));
  state->X_WV.yaw = yaw1;
  state->speed = v1;
  state->road_wheel = delta1;
}

}  // namespace

double SlipAngle(const KinematicModelParams& params, double road_wheel) {
  return Geometry(params, road_wheel).slip;
}

double RoadWheelRateLimit(const KinematicModelParams& params) {
  // not * units::kRadPerDeg: for some rates that rounds differently, and results would change
  return params.steer_rate_limit_dps * std::numbers::pi / 180.0 / params.steer_ratio;
}

void StepKinematic(const KinematicModelParams& params, double road_wheel_cmd, double v_ref,
                   double dt, KinematicState* state) {
  const double target =
      std::clamp(road_wheel_cmd, -params.max_road_wheel_rad, params.max_road_wheel_rad);
  const double rate = RoadWheelRateLimit(params);
  // Simpson's rule is fourth order only where speed and steer are smooth: split the step where the
  // actuator reaches its target and where the speed loop leaves saturation.
  double kinks[2] = {rate > 0.0 ? std::abs(target - state->road_wheel) / rate : dt,
                     SaturatedDuration(params, state->speed, v_ref, dt)};
  if (kinks[1] < kinks[0]) {
    std::swap(kinks[0], kinks[1]);
  }
  double done = 0.0;
  for (const double kink : kinks) {
    if (kink > done && kink < dt) {
      SmoothStep(params, target, v_ref, kink - done, state);
      done = kink;
    }
  }
  SmoothStep(params, target, v_ref, dt - done, state);
}

}  // namespace teleopsim::control
