#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>

#include "physics/drive_control.h"
#include "physics/environment.h"
#include "physics/steering_actuator.h"
#include "physics/tyre.h"
#include "physics/vehicle_params.h"
#include "physics/vehicle_state.h"

class btMultiBody;
class btMultiBodyDynamicsWorld;

namespace teleopsim::physics {

// What the controllers ask of the car, held through each plant step.
struct VehicleCommand {
  double steer_wheel = 0.0;    // steering-wheel angle command, rad
  double accel_request = 0.0;  // longitudinal acceleration request, m/s^2
};

// Where a run places the car: on the ground, wheels rolling, suspension at static equilibrium.
struct VehicleStart {
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();  // CG position over the ground, m
  double yaw = 0.0;                               // rad
  double speed = 0.0;                             // forward, m/s
};

// The 14-dof car, stepped at 1 / dt Hz:
// | input  | VehicleCommand; the environment (ground, mu per wheel, wind per axle station)    |
// | state  | Bullet btMultiBody: sprung body 6 dof + 4 prismatic suspension links; our own  |
// |        | 4 wheel spins, 4 tyre relaxation states, steering actuator, TC/ABS limits       |
// | output | VehicleState                                                                     |
// Bullet (float64) integrates the rigid bodies; tyre, suspension, aero and drive forces are
// computed here and applied before each Bullet step.
class Vehicle {
 public:
  Vehicle(const VehicleParams& params, const Environment& environment, double dt);
  ~Vehicle();
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  // places the car and clears every internal state (actuator, TC/ABS, tyre deflections); the
  // simulated time goes on
  void Reset(const VehicleStart& start);
  void Step(const VehicleCommand& command);

  const VehicleState& state() const { return state_; }
  const VehicleParams& params() const { return params_; }
  double dt() const { return dt_; }
  // FNV-1a hash of every integrated state variable, for determinism checks
  std::uint64_t StateHash() const;
  // static load per wheel the geometry implies (sprung share + unsprung weight), N
  std::array<double, kWheels> StaticWheelLoads() const;

 private:
  struct Corner;
  void BuildMultiBody();
  void UpdateWheelSteer();
  Corner ComputeCorner(int wheel) const;
  void ApplyCornerForces(const std::array<Corner, kWheels>& corners,
                         const DriveControl::Torques& torques);
  void ApplyBodyForces();
  void UpdateState();
  Eigen::Matrix3d RotationWB() const;

  const VehicleParams params_;
  const Environment& environment_;
  const double dt_;

  // Bullet objects (owned; declared in vehicle.cpp to keep Bullet headers out of this one)
  struct BulletWorld;
  std::unique_ptr<BulletWorld> bullet_;
  btMultiBody* body_ = nullptr;

  // derived geometry, fixed at construction
  double sprung_mass_ = 0.0;
  Eigen::Vector3d cg_offset_B_ = Eigen::Vector3d::Zero();  // whole-car CG minus sprung CG, in B
  std::array<Eigen::Vector3d, kWheels> pivot_B_{};         // static wheel centre, from sprung CG
  std::array<double, kWheels> preload_{};                  // static spring force, N
  std::array<TyreParams, kWheels> tyre_params_{};          // the tyre with its corner mass
  double sprung_cg_height_ = 0.0;                          // over the ground at rest, m

  // integrated state besides Bullet's
  SteeringActuator actuator_;
  DriveControl drive_;
  std::array<double, kWheels> omega_{};
  std::array<TyreSlipState, kWheels> slip_{};
  std::array<double, kWheels> mu_hint_{};
  std::array<double, 2> wind_hint_{};
  std::array<double, kWheels> wheel_steer_{};
  double front_lateral_force_ = 0.0;  // last step's, for compliance steer

  // last step's forces and torques, reported in the state
  std::array<TyreOutput, kWheels> tyre_{};
  std::array<double, kWheels> fz_{};
  std::array<double, kWheels> mu_{};
  std::array<double, kWheels> last_drive_{};
  std::array<double, kWheels> brake_torque_{};
  Eigen::Vector2d wind_W_ = Eigen::Vector2d::Zero();
  double aero_side_force_ = 0.0;
  Eigen::Vector3d prev_v_W_ = Eigen::Vector3d::Zero();
  long steps_ = 0;  // plant steps since construction

  VehicleState state_;
};

}  // namespace teleopsim::physics
