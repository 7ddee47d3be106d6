#pragma once

#include <cmath>

#include "control/grip_limit.h"
#include "control/nmpc.h"

// The NMPC's prediction model over one shooting interval, shared by the NLP's values
// (control/nmpc_problem.cpp) and its derivatives (control/nmpc_derivatives.cpp); private to them.
namespace teleopsim::control::nmpc_model {

struct ModelConstants {
  double dt = 0.0;                // s
  double rear_ratio = 0.0;        // lR / L
  double inv_wheelbase = 0.0;     // 1 / L, 1/m
  double yaw_rate_offset = 0.0;   // rad/s
  double lateral_velocity = 0.0;  // m/s
  double inv_capacity = 0.0;      // 1 / lateral-acceleration capacity, s^2/m (0: unlimited)
};

template <typename T>
struct SteerGeometry {
  T cos_slip;
  T sin_slip;
  T curvature;  // yaw' / v, 1/m
};

template <typename T>
struct PoseRate {
  T x;
  T y;
  T yaw;
};

// Every intermediate is stored as T: AutoDiff expressions kept as `auto` would dangle.
template <typename T>
SteerGeometry<T> Geometry(const ModelConstants& c, const T& delta) {
  using std::sqrt;
  using std::tan;
  const T tan_delta = tan(delta);
  const T tan_slip = c.rear_ratio * tan_delta;
  const T cos_slip = 1.0 / sqrt(1.0 + tan_slip * tan_slip);
  const T sin_slip = tan_slip * cos_slip;
  const T curvature = cos_slip * tan_delta * c.inv_wheelbase;
  return {cos_slip, sin_slip, curvature};
}

// The yaw rate of speed v on the steering geometry g, its lateral acceleration limited by the
// capacity; inv_capacity_lat is 1 / the capacity left beside the longitudinal acceleration.
template <typename T>
T YawRate(const ModelConstants& c, const T& v, const SteerGeometry<T>& g,
          const T& inv_capacity_lat) {
  const T kinematic = v * g.curvature;
  return kinematic * GripFactor(T(v * kinematic * inv_capacity_lat)) + c.yaw_rate_offset;
}

// The rates at a heading `offset` from the interval's initial yaw, in the frame of that yaw.
template <typename T>
PoseRate<T> Rate(const ModelConstants& c, const T& offset, const T& v, const SteerGeometry<T>& g,
                 const T& inv_capacity_lat) {
  using std::cos;
  using std::sin;
  const T cos_offset = cos(offset);
  const T sin_offset = sin(offset);
  const T x =
      v * (cos_offset * g.cos_slip - sin_offset * g.sin_slip) - c.lateral_velocity * sin_offset;
  const T y =
      v * (sin_offset * g.cos_slip + cos_offset * g.sin_slip) + c.lateral_velocity * cos_offset;
  return {x, y, YawRate(c, v, g, inv_capacity_lat)};
}

// One RK4 step's pose increment in the frame of the interval's initial yaw. v and delta are
// linear in time within the interval, so the stages' v and delta are exact and the geometry at
// the midpoint is shared by stages 2 and 3; stage 1 is at offset 0.
template <typename T>
PoseRate<T> LocalIncrement(const ModelConstants& c, const T& v, const T& delta, const T& steer_rate,
                           const T& accel) {
  const double h = c.dt;
  const T delta_mid = delta + 0.5 * h * steer_rate;
  const T delta_end = delta + h * steer_rate;
  const T v_mid = v + 0.5 * h * accel;
  const T v_end = v + h * accel;
  const SteerGeometry<T> g0 = Geometry(c, delta);
  const SteerGeometry<T> g_mid = Geometry(c, delta_mid);
  const SteerGeometry<T> g_end = Geometry(c, delta_end);
  // a soft friction circle: braking or driving at the capacity leaves half of it sideways
  const T accel_share = accel * c.inv_capacity;
  const T inv_capacity_lat = c.inv_capacity * (1.0 + accel_share * accel_share);
  const PoseRate<T> k1{v * g0.cos_slip, v * g0.sin_slip + c.lateral_velocity,
                       YawRate(c, v, g0, inv_capacity_lat)};
  const PoseRate<T> k2 = Rate(c, T(0.5 * h * k1.yaw), v_mid, g_mid, inv_capacity_lat);
  const PoseRate<T> k3 = Rate(c, T(0.5 * h * k2.yaw), v_mid, g_mid, inv_capacity_lat);
  const PoseRate<T> k4 = Rate(c, T(h * k3.yaw), v_end, g_end, inv_capacity_lat);
  const double w = h / 6.0;
  const T dx = w * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
  const T dy = w * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
  const T dyaw = w * (k1.yaw + 2.0 * k2.yaw + 2.0 * k3.yaw + k4.yaw);
  return {dx, dy, dyaw};
}

inline ModelConstants Constants(const NmpcParams& p, double dt, double yaw_rate_offset,
                                double lateral_velocity, double inv_capacity) {
  return {dt,
          p.cg_to_rear_m / p.wheelbase_m,
          1.0 / p.wheelbase_m,
          yaw_rate_offset,
          lateral_velocity,
          inv_capacity};
}

}  // namespace teleopsim::control::nmpc_model
