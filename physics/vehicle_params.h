#pragma once

#include <string>

#include "physics/aero.h"
#include "physics/tyre.h"

namespace teleopsim::physics {

// Parameters of the 14-dof car: an immutable model, loaded once (assets/vehicles/*.toml through
// the vehicle.* configuration keys). Defaults: the paper's car (tab:vehicleParameters) completed
// with typical values for a mid-size FWD sedan (docs/design.md sections 4 and 13).

struct AxleSuspensionParams {
  double spring_rate_npm = 28.3e3;       // wheel rate of one corner spring, N/m (~1.35 Hz ride)
  double damping_bump_nspm = 1.6e3;      // corner damper in compression, N s/m (zeta ~0.3)
  double damping_rebound_nspm = 2.4e3;   // corner damper in extension, N s/m
  double anti_roll_nm_per_rad = 43.0e3;  // anti-roll bar, roll stiffness of the axle, N m/rad
  double bump_travel_m = 0.08;           // static position to bump stop, m
  double rebound_travel_m = 0.10;        // static position to rebound stop, m
  double stop_rate_npm = 300e3;          // bump/rebound stop stiffness, N/m
  double track_m = 1.55;                 // track width, m
  double unsprung_mass_kg = 42.0;        // one corner (wheel, hub, brake, half the links), kg
  double wheel_inertia_kgm2 = 1.2;       // spin inertia of one wheel incl. its driveline share
};

struct SteeringParams {
  double ratio = 16.0;                   // steering-wheel angle / road-wheel angle
  double rate_limit_dps = 360.0;         // actuator limit at the steering wheel, deg/s
  double max_road_wheel_deg = 35.0;      // road-wheel angle limit, deg
  double ackermann = 1.0;                // 0 parallel steer, 1 full Ackermann
  double compliance_rad_per_n = 4.2e-6;  // front toe-out per N of axle lateral force, rad/N
};

struct PowertrainParams {
  double max_drive_torque_nm = 2500.0;  // at the front wheels (sum), N m
  double max_power_w = 90e3;            // at the wheels, W
  double max_brake_front_nm = 2500.0;   // per front wheel, N m
  double max_brake_rear_nm = 1200.0;    // per rear wheel, N m
  double brake_balance_front = 0.70;    // share of brake torque on the front axle
  double rolling_resistance = 0.015;    // coefficient, -
  double max_accel_mps2 = 6.0;  // acceleration request limits (the tyres limit first), m/s^2
  double max_decel_mps2 = 10.0;
  bool traction_control = true;  // hold the driven wheels near peak slip
  bool abs = true;               // hold braked wheels near peak slip
  double slip_target = 0.09;     // TC/ABS slip ratio target (near peak on 0.33-1.0 mu)
};

struct VehicleParams {
  std::string name = "sedan";
  double mass_kg = 1681.0;            // whole vehicle, kg
  double yaw_inertia_kgm2 = 2600.0;   // whole vehicle about the CG, kg m^2
  double front_axle_mass_kg = 871.6;  // static axle loads / g, kg
  double rear_axle_mass_kg = 809.4;
  double cg_to_front_m = 1.3;  // lF, m
  double cg_to_rear_m = 1.4;   // lR, m
  double cg_height_m = 0.55;   // whole vehicle, m
  double sprung_roll_inertia_kgm2 = 550.0;
  double sprung_pitch_inertia_kgm2 = 2300.0;
  AxleSuspensionParams front;
  AxleSuspensionParams rear = RearAxleDefaults();
  SteeringParams steering;
  PowertrainParams powertrain;
  TyreParams tyre;
  AeroParams aero;

  double wheelbase() const { return cg_to_front_m + cg_to_rear_m; }

  static AxleSuspensionParams RearAxleDefaults() {
    AxleSuspensionParams rear;
    rear.spring_rate_npm = 26.4e3;
    rear.damping_bump_nspm = 1.5e3;
    rear.damping_rebound_nspm = 2.2e3;
    rear.anti_roll_nm_per_rad = 20.0e3;
    rear.unsprung_mass_kg = 38.0;
    rear.wheel_inertia_kgm2 = 0.9;
    return rear;
  }
};

}  // namespace teleopsim::physics
