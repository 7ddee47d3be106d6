#pragma once

#include <limits>

namespace teleopsim::control {

// Vehicle-side estimate of what the NMPC's kinematic model misses, from the car's own sensors
// only (IMU yaw rate and lateral velocity, steering and wheel-speed sensors), at the plant rate:
// | input  | measured speed v, lateral velocity vy (body), yaw rate r, road-wheel angle delta |
// | state  | lateral-acceleration capacity, low-pass filtered yaw-rate and lateral-velocity  |
// |        | offsets                                                                          |
// | output | capacity a_max, yaw-rate offset r - r_model, lateral-velocity offset vy - vy_kin  |
// r_model = v kappa GripFactor(v^2 kappa / a_max) (grip_limit.h) and vy_kin = v sin(beta) are the
// NMPC model's at the CG, kappa = cos(beta) tan(delta) / L. Capacity: the car turns less than it
// steers when its tyres saturate, so the achieved lateral acceleration v r against the demanded
// v^2 kappa (steering corrected by the car's linear understeer, which is no saturation) gives,
// through the model's own limit, the capacity that explains it. A lower value is taken within
// `capacity_drop_time_s`, the way back to the nominal dry-road value is slow
// (`capacity_recover_time_s`): grip is not seen while it is not used, and forgetting a low-mu
// patch at once would send the car back into the slide it just left. What the limit does not
// explain (a gust, compliance, a yaw transient) shows as the offsets, held constant over the
// NMPC's horizon. It never reads the track's mu map or wind field.
struct DisturbanceEstimatorParams {
  double time_constant_s = 0.2;  // low-pass of the offsets, s: past the tyres' relaxation
  double wheelbase_m = 2.7;
  double cg_to_rear_m = 1.4;
  double min_speed_mps = 1.0;  // below it the offsets fade: kinematics hold at a crawl
  bool estimate_capacity = true;
  // Dry road: the sedan's steady-circle maximum, `teleopsim maneuver steady-circle` 9.58 m/s^2
  // (0.98 mu g; docs/design.md section 4.8 expects 0.85-0.95 mu g), a little under it.
  double nominal_capacity_mps2 = 9.5;
  double min_capacity_mps2 = 1.5;  // floor of the estimate (mu ~0.15), m/s^2
  double capacity_drop_time_s = 0.2;
  double capacity_recover_time_s = 3.0;  // ~20 m at 26 km/h, longer than a low-mu turn's exit
  // The car's linear understeer at the road wheel: the steady-circle figure of docs/design.md
  // section 4.7 (2.5 deg/g; `teleopsim maneuver steady-circle` measures the sedan at 2.49). The
  // step steer (app/sim/maneuver.cpp) reads the default as its nominal gradient.
  double understeer_deg_per_g = 2.5;
  double min_demand_mps2 = 1.0;  // below it the capacity is not observed
  // Achieving this share of the demand is still the linear range (understeer and compliance
  // scatter, yaw transients): only the shortfall beyond it is read as saturation.
  double linear_share = 0.85;
};

class DisturbanceEstimator {
 public:
  explicit DisturbanceEstimator(const DisturbanceEstimatorParams& params);

  void Update(double speed, double lateral_velocity, double yaw_rate, double road_wheel, double dt);
  void Reset();
  double yaw_rate_offset() const { return yaw_rate_offset_; }
  double lateral_velocity_offset() const { return lateral_velocity_offset_; }
  // m/s^2; infinity when the capacity is not estimated (the pure kinematic model)
  double lateral_capacity() const { return capacity_; }

 private:
  void UpdateCapacity(double speed, double yaw_rate, double road_wheel, double dt);

  DisturbanceEstimatorParams params_;
  double capacity_ = std::numeric_limits<double>::infinity();
  double yaw_rate_offset_ = 0.0;
  double lateral_velocity_offset_ = 0.0;
};

}  // namespace teleopsim::control
