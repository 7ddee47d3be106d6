#pragma once

#include <numbers>

// Unit conversions and physical constants, one definition each for physics, control and app
// (render must not include physics: it keeps its own). A conversion is named k<To>Per<From>:
// value_to = value_from * kToPerFrom = value_from / kFromPerTo. Both directions exist because
// x * kRadPerDeg and x / kDegPerRad can differ in the last bit: each use keeps the operation its
// results were measured with.
namespace teleopsim::units {

inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;
inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;
inline constexpr double kMpsPerKmh = 1.0 / 3.6;
inline constexpr double kKmhPerMps = 3.6;
// m/s^2: the model's g, not the standard 9.80665 (the reference wheel loads 4275 / 3970 N use it)
inline constexpr double kGravity = 9.81;

}  // namespace teleopsim::units
