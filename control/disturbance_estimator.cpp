#include "control/disturbance_estimator.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::control {

void DisturbanceEstimator::Update(double speed, double lateral_velocity, double yaw_rate,
                                  double road_wheel, double dt) {
  const double tan_beta = params_.cg_to_rear_m * std::tan(road_wheel) / params_.wheelbase_m;
  const double cos_beta = 1.0 / std::sqrt(1.0 + tan_beta * tan_beta);
  const double r_kin = speed * cos_beta * std::tan(road_wheel) / params_.wheelbase_m;
  const double vy_kin = speed * tan_beta * cos_beta;
  const double weight = std::clamp(speed / params_.min_speed_mps, 0.0, 1.0);
  const double alpha = dt / (params_.time_constant_s + dt);
  yaw_rate_offset_ += alpha * (weight * (yaw_rate - r_kin) - yaw_rate_offset_);
  lateral_velocity_offset_ +=
      alpha * (weight * (lateral_velocity - vy_kin) - lateral_velocity_offset_);
}

}  // namespace teleopsim::control
