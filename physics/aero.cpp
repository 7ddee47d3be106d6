#include "physics/aero.h"

#include <algorithm>
#include <cmath>

#include "physics/units.h"

namespace teleopsim::physics {
namespace {

double Interpolate(const AeroParams& p, const std::array<double, AeroParams::kTable>& table,
                   double angle_deg) {
  const auto it = std::upper_bound(p.angle_deg.begin(), p.angle_deg.end(), angle_deg);
  if (it == p.angle_deg.begin())
    return table.front();
  if (it == p.angle_deg.end())
    return table.back();
  const auto i = static_cast<std::size_t>(it - p.angle_deg.begin());
  const double t = (angle_deg - p.angle_deg[i - 1]) / (p.angle_deg[i] - p.angle_deg[i - 1]);
  return table[i - 1] + t * (table[i] - table[i - 1]);
}

}  // namespace

AeroLoads ComputeAero(const AeroParams& params, const Eigen::Vector3d& air_velocity_B) {
  AeroLoads loads;
  // the air arrives from direction -v_r: head-on is 0 deg, from the left positive
  const double head = -air_velocity_B.x();
  const double side = -air_velocity_B.y();
  const double speed2 = head * head + side * side;
  loads.relative_speed = std::sqrt(speed2);
  if (speed2 < 1e-12)
    return loads;
  loads.relative_angle = std::atan2(side, head);
  // the table covers 0-90 deg; air from behind uses the mirrored angle
  double angle = std::abs(loads.relative_angle) * units::kDegPerRad;
  const double fore = angle <= 90.0 ? 1.0 : -1.0;
  if (angle > 90.0)
    angle = 180.0 - angle;
  const double q = 0.5 * params.air_density * speed2 * params.frontal_area_m2;
  const double downwind = side > 0.0 ? -1.0 : 1.0;  // +y when the air comes from the right
  loads.force_B.x() = -fore * q * Interpolate(params, params.c_drag, angle);
  loads.force_B.y() = downwind * q * Interpolate(params, params.c_side, angle);
  loads.moment_B.x() =
      -downwind * q * params.ref_length_m * Interpolate(params, params.c_roll, angle);
  loads.moment_B.z() =
      downwind * q * params.ref_length_m * Interpolate(params, params.c_yaw, angle);
  return loads;
}

}  // namespace teleopsim::physics
