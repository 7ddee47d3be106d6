#pragma once

#include <cmath>
#include <limits>

namespace teleopsim::control {

// The NMPC's friction limit (docs/design.md section 7.3; the capacity is estimated from the car's
// own sensors, section 7.2): the lateral acceleration a kinematic single track demands,
// q = v^2 kappa, is what the tyres deliver up to a capacity a_max and saturates beyond it,
//   a = q / (1 + (q / a_max)^4)^(1/4),
// smooth, odd, monotone, within 1.5 % of q up to half the capacity and tending to +-a_max. The
// fourth power keeps the dry-road model kinematic (region A at 26 km/h uses 40 % of the dry
// capacity: 0.6 %) while a car asked for more than the road holds gains nothing from more
// steering, only from less speed.
// T is double or an automatic-differentiation type (sqrt only).
template <typename T>
T GripFactor(const T& demand_over_capacity) {
  using std::sqrt;
  const T q2 = demand_over_capacity * demand_over_capacity;
  return 1.0 / sqrt(sqrt(1.0 + q2 * q2));
}

// The capacity a_max for which the limit turns a demanded lateral acceleration into the achieved
// one (both one sign, |achieved| < |demand|); infinity when the car achieves what it demands.
inline double CapacityFromSaturation(double demand, double achieved) {
  const double ratio = std::abs(achieved) / std::abs(demand);
  if (!(ratio < 1.0) || demand * achieved <= 0.0)
    return std::numeric_limits<double>::infinity();
  const double r2 = ratio * ratio;
  return std::abs(demand) / std::sqrt(std::sqrt(1.0 / (r2 * r2) - 1.0));
}

}  // namespace teleopsim::control
