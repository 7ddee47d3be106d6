#pragma once

// Independent references for the validation maneuvers, derived from the car's parameters alone
// (never from the Vehicle's code): the linear single-track model with the tyre's cornering
// stiffness at the static loads, front compliance steer and first-order tyre relaxation; the
// steady roll and lateral load transfer of the roll-stiffness split; and the aerodynamic loads
// read from the coefficient table. Formulas: docs/design.md sections 4.3-4.8.

#include <functional>
#include <vector>

#include "physics/vehicle_params.h"

namespace teleopsim::app::reference {

// Cornering stiffness |Ky| of one tyre at load `fz` (N), N/rad:
// |PKY1| Fz0' sin(2 atan(Fz / (PKY2 Fz0'))), Fz0' = FNOMIN LFZO (PAC2002, B C D at zero slip).
double TyreCorneringStiffness(const physics::TyreParams& tyre, double fz);
// Lateral relaxation length, m: PTY1 sin(2 atan(Fz / (PTY2 Fz0'))) R0 LFZO.
double TyreRelaxationLength(const physics::TyreParams& tyre, double fz);

// The linear single-track (bicycle) model of a car.
struct SingleTrack {
  double mass = 0.0;         // kg
  double yaw_inertia = 0.0;  // kg m^2
  double a = 0.0;            // CG to front axle, m
  double b = 0.0;            // CG to rear axle, m
  double front_mass = 0.0;   // static axle loads / g, kg
  double rear_mass = 0.0;
  double cf = 0.0;          // front axle cornering stiffness (two tyres at static load), N/rad
  double cr = 0.0;          // rear axle, N/rad
  double compliance = 0.0;  // front toe-out per N of front-axle lateral force, rad/N
  double sigma_f = 0.0;     // relaxation lengths at the static loads, m
  double sigma_r = 0.0;
  double steer_ratio = 1.0;
};
SingleTrack SingleTrackOf(const physics::VehicleParams& params);

// Steady-state understeer gradient of the linear model, rad per m/s^2:
// K = m_f / Cf - m_r / Cr + c m_f (compliance steer c m_f ay takes road-wheel angle away).
double UndersteerGradient(const SingleTrack& car);

// The same gradient with the lateral load transfer of RollOf (below) on each axle: the two tyres
// of an axle at Fz +- dFz have less cornering stiffness together than at Fz (Ky is concave in Fz),
// so each axle's slip angle is m_i a_y / (Ky(Fz + dFz) + Ky(Fz - dFz)); the slope of the steer
// angle over a_y is fitted by least squares over [low_g, high_g], as the maneuver fits it.
double UndersteerGradientWithLoadTransfer(const physics::VehicleParams& params, double low_g,
                                          double high_g);

// One state of the single-track model at constant forward speed.
struct Sample {
  double t = 0.0;    // s
  double x = 0.0;    // CG position in the world, m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
  double vy = 0.0;   // lateral velocity in the body frame, m/s
  double r = 0.0;    // yaw rate, rad/s
};
// External lateral force (N, body y) and yaw moment about the CG (N m) on the car.
struct Load {
  double fy = 0.0;
  double mz = 0.0;
};
// Integrates the model from rest on a straight line (explicit Euler at `dt`, s) from t = 0 to
// `t_end`: forward speed `v` (m/s), road-wheel angle `steer(t)` (rad), external load `load(state)`.
// The axle forces relax toward C alpha with the time constant sigma / v.
std::vector<Sample> Simulate(const SingleTrack& car, double v, double dt, double t_end,
                             const std::function<double(double)>& steer,
                             const std::function<Load(const Sample&)>& load);

// Steady roll in a turn, with the roll axis where this model has it: the suspension links are
// prismatic along the body's z, so the tyre side forces act at the ground (roll centre at the
// ground) while the body swings about the wheel centres (the sprung CG moves out by (h_s - r) phi).
// Each axle's roll stiffness is springs plus anti-roll bar, K_s = k T^2 / 2 + K_arb, in series
// with its tyres, K_t = k_t T^2 / 2; the body rolls as one, so each axle takes the moment
// K_i phi and
//   phi / a_y = m h / (K_f + K_r - m_s g (h_s - r)),   dFz_i = K_i phi / T_i (each wheel).
struct Roll {
  double roll_rad_per_g = 0.0;
  double front_transfer_n_per_g = 0.0;  // load each outer front wheel gains per g, N
  double rear_transfer_n_per_g = 0.0;
};
Roll RollOf(const physics::VehicleParams& params);

// The aerodynamic side force (N, body y) and yaw moment (N m, about the road point midway between
// the axles) from the coefficient table, for the air velocity relative to the car (air_x, air_y)
// in the body frame: 0.5 rho A c v^2 and 0.5 rho A l c_m v^2, linear in the table's angle.
Load TableSideLoads(const physics::AeroParams& aero, double air_x, double air_y);

}  // namespace teleopsim::app::reference
