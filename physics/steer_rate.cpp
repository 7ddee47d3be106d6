#include "physics/steer_rate.h"

#include <algorithm>
#include <cmath>

#include "physics/units.h"

namespace teleopsim::physics {
namespace {

// d/ds atan(L k(s)) = L k' / (1 + (L k)^2)
double Gradient(double curvature, double sharpness, const SteerRateParams& p) {
  const double lk = p.wheelbase_m * curvature;
  return p.steer_ratio * units::kDegPerRad * std::abs(p.wheelbase_m * sharpness) / (1.0 + lk * lk);
}

}  // namespace

double SteeringWheelGradient(const CenterlinePoint& point, const SteerRateParams& params) {
  return Gradient(point.curvature, point.sharpness, params);
}

double MaxSteeringWheelGradient(const Track& track, double s_start, double s_end,
                                const SteerRateParams& params) {
  double best = 0.0;
  for (int seg = track.SegmentAt(s_start); seg < static_cast<int>(track.def().segments.size());
       ++seg) {
    const double a = std::max(s_start, track.segment_start(seg));
    const double b = std::min(s_end, track.segment_start(seg + 1));
    if (a >= b)
      break;
    // within a segment the curvature is linear in s, so the gradient peaks where |k| is least
    const CenterlinePoint pa = track.At(a);
    const double ka = pa.curvature;
    const double kb = pa.curvature + pa.sharpness * (b - a);
    const double k_min = (ka > 0.0) != (kb > 0.0) ? 0.0 : std::min(std::abs(ka), std::abs(kb));
    best = std::max(best, Gradient(k_min, pa.sharpness, params));
  }
  return best;
}

}  // namespace teleopsim::physics
