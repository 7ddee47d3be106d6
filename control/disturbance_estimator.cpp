#include "control/disturbance_estimator.h"

#include <algorithm>
#include <cmath>

#include "control/grip_limit.h"
#include "physics/units.h"

namespace teleopsim::control {
namespace {

// The kinematic single track's curvature at road-wheel angle delta, and its CG slip.
struct Kinematics {
  double curvature;  // 1/m
  double sin_slip;
};
Kinematics KinematicsAt(const DisturbanceEstimatorParams& p, double delta) {
  const double tan_beta = p.cg_to_rear_m * std::tan(delta) / p.wheelbase_m;
  const double cos_beta = 1.0 / std::sqrt(1.0 + tan_beta * tan_beta);
  return {cos_beta * std::tan(delta) / p.wheelbase_m, tan_beta * cos_beta};
}

}  // namespace

DisturbanceEstimator::DisturbanceEstimator(const DisturbanceEstimatorParams& params)
    : params_(params) {
  Reset();
}

void DisturbanceEstimator::Reset() {
  capacity_ = params_.estimate_capacity ? params_.nominal_capacity_mps2
                                        : std::numeric_limits<double>::infinity();
  yaw_rate_offset_ = lateral_velocity_offset_ = 0.0;
}

void DisturbanceEstimator::UpdateCapacity(double speed, double yaw_rate, double road_wheel,
                                          double dt) {
  const double achieved = speed * yaw_rate;
  constexpr double kRadPerDegPerG = units::kRadPerDeg / units::kGravity;
  const double delta = road_wheel - params_.understeer_deg_per_g * kRadPerDegPerG * achieved;
  const double demand = speed * speed * KinematicsAt(params_, delta).curvature;
  const double observed = std::abs(demand) < params_.min_demand_mps2
                              ? params_.nominal_capacity_mps2
                              : CapacityFromSaturation(params_.linear_share * demand, achieved);
  const double target =
      std::clamp(observed, params_.min_capacity_mps2, params_.nominal_capacity_mps2);
  const double tau =
      target < capacity_ ? params_.capacity_drop_time_s : params_.capacity_recover_time_s;
  capacity_ += dt / (tau + dt) * (target - capacity_);
}

void DisturbanceEstimator::Update(double speed, double lateral_velocity, double yaw_rate,
                                  double road_wheel, double dt) {
  if (params_.estimate_capacity)
    UpdateCapacity(speed, yaw_rate, road_wheel, dt);
  const Kinematics k = KinematicsAt(params_, road_wheel);
  const double r_model = speed * k.curvature * GripFactor(speed * speed * k.curvature / capacity_);
  const double vy_kin = speed * k.sin_slip;
  const double weight = std::clamp(speed / params_.min_speed_mps, 0.0, 1.0);
  const double alpha = dt / (params_.time_constant_s + dt);
  yaw_rate_offset_ += alpha * (weight * (yaw_rate - r_model) - yaw_rate_offset_);
  lateral_velocity_offset_ +=
      alpha * (weight * (lateral_velocity - vy_kin) - lateral_velocity_offset_);
}

}  // namespace teleopsim::control
