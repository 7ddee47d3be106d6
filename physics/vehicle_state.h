#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace teleopsim::physics {

// Wheel order everywhere: front left, front right, rear left, rear right.
enum Wheel : int { kFL = 0, kFR = 1, kRL = 2, kRR = 3 };
inline constexpr int kWheels = 4;

// What the car's sensors and the simulation log can see: the only view of the vehicle other
// modules read. Frames: W world (z up), B body (sprung-mass CG; x forward, y left, z up).
struct VehicleState {
  double t = 0.0;  // simulated time, s

  // pose of B in W
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // m
  double roll = 0.0;                               // rad (ZYX Euler angles)
  double pitch = 0.0;
  double yaw = 0.0;

  // velocities in B, m/s and rad/s
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_B = Eigen::Vector3d::Zero();
  // what an IMU at the CG reads: specific force (acceleration minus gravity) in B, m/s^2
  Eigen::Vector3d specific_force_B = Eigen::Vector3d::Zero();
  // acceleration of the CG in the horizontal frame H (yawed with the car, z up), m/s^2: the
  // ax, ay of vehicle-dynamics tests
  Eigen::Vector3d accel_H = Eigen::Vector3d::Zero();

  // steering: the actuator's steering-wheel angle and the road-wheel angles after compliance
  double steer_wheel = 0.0;                   // rad
  double road_wheel = 0.0;                    // rad, mean of the front wheels
  std::array<double, kWheels> wheel_steer{};  // rad

  struct WheelState {
    double omega = 0.0;  // spin, rad/s
    double fx = 0.0;     // tyre force in the contact frame, N (longitudinal, lateral, normal)
    double fy = 0.0;
    double fz = 0.0;
    double slip_ratio = 0.0;    // relaxed slips the tyre model used
    double slip_angle = 0.0;    // rad
    double mu = 0.0;            // road friction at the contact point
    double travel = 0.0;        // suspension extension from static, m (positive: wheel down)
    double drive_torque = 0.0;  // N m
    double brake_torque = 0.0;  // N m
  };
  std::array<WheelState, kWheels> wheels{};

  // aerodynamics: the wind at the car (mean of the axle stations) and the side force, W and B
  Eigen::Vector2d wind_W = Eigen::Vector2d::Zero();  // m/s
  double aero_side_force = 0.0;                      // N, in B

  double speed() const { return v_B.head<2>().norm(); }
};

}  // namespace teleopsim::physics
