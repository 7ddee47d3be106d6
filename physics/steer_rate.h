#pragma once

#include <vector>

#include "physics/track.h"

namespace teleopsim::physics {

// The steering-wheel rate a track asks for at a speed (paper eqs. for fig:10_steerRateRequirement):
// delta(s) = atan(L * curvature(s)) at the road wheels, and the steering-wheel rate is
// |d delta / ds| * V * ratio. It is a geometric estimate (Ackermann, no slip).
struct SteerRateParams {
  double wheelbase_m = 2.7;   // L, m
  double steer_ratio = 16.0;  // steering-wheel angle per road-wheel angle
  double limit_dps = 360.0;   // steering actuator limit at the steering wheel, deg/s
};

// Steering-wheel angle gradient |d delta_sw / ds| at one centreline point, deg/m.
double SteeringWheelGradient(const CenterlinePoint& point, const SteerRateParams& params);

// Largest gradient over [s_start, s_end], exact for the piecewise-linear curvature, deg/m.
double MaxSteeringWheelGradient(const Track& track, double s_start, double s_end,
                                const SteerRateParams& params);

// Steering-wheel rate requirement at `speed_mps` for a gradient, deg/s.
inline double SteerRateRequirement(double gradient_deg_per_m, double speed_mps) {
  return gradient_deg_per_m * speed_mps;
}

}  // namespace teleopsim::physics
