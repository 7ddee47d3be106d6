#pragma once

namespace teleopsim::control {

// Vehicle-side estimate of what the NMPC's kinematic model misses, from the car's own sensors
// only (IMU yaw rate and lateral velocity, steering and wheel-speed sensors), at the plant rate:
// | input  | measured speed v, lateral velocity vy (body), yaw rate r, road-wheel angle delta |
// | state  | low-pass filtered yaw-rate and lateral-velocity offsets                          |
// | output | yaw-rate offset r - r_kin and lateral-velocity offset vy - vy_kin                 |
// where r_kin = v cos(beta) tan(delta) / L and vy_kin = v sin(beta) are the kinematic model's at
// the CG. Slip on low friction (the car turns less than it steers) and a crosswind (it drifts)
// show up as these offsets; the NMPC holds them constant over its horizon. It never reads the
// track's mu map or wind field.
struct DisturbanceEstimatorParams {
  double time_constant_s = 0.2;  // low-pass, s: past the tyres' relaxation, under a gust's rise
  double wheelbase_m = 2.7;
  double cg_to_rear_m = 1.4;
  double min_speed_mps = 1.0;  // below it the offsets fade: kinematics hold at a crawl
};

class DisturbanceEstimator {
 public:
  explicit DisturbanceEstimator(const DisturbanceEstimatorParams& params) : params_(params) {}

  void Update(double speed, double lateral_velocity, double yaw_rate, double road_wheel, double dt);
  void Reset() { yaw_rate_offset_ = lateral_velocity_offset_ = 0.0; }
  double yaw_rate_offset() const { return yaw_rate_offset_; }
  double lateral_velocity_offset() const { return lateral_velocity_offset_; }

 private:
  DisturbanceEstimatorParams params_;
  double yaw_rate_offset_ = 0.0;
  double lateral_velocity_offset_ = 0.0;
};

}  // namespace teleopsim::control
