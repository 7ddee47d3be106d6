#pragma once

#include <Eigen/Core>
#include <array>

namespace teleopsim::physics {

// Aerodynamic loads from the wind relative to the car, with coefficients tabulated against the
// relative-wind (yaw) angle up to 90 deg: at 4-7 m/s in a 20 m/s gust the angle is 70-80 deg,
// where a linear slope is meaningless. Values: docs/design.md section 4.8 (typ).
struct AeroParams {
  double frontal_area_m2 = 2.2;  // reference area A, m^2
  double ref_length_m = 2.7;     // reference length l for moments (wheelbase), m
  double air_density = 1.2;      // rho, kg/m^3
  // loads act about a reference point on the road midway between the axles
  static constexpr int kTable = 9;
  std::array<double, kTable> angle_deg = {0, 5, 10, 15, 20, 30, 40, 60, 90};
  std::array<double, kTable> c_drag = {0.30, 0.31, 0.33, 0.36, 0.39, 0.45, 0.50, 0.45, 0.10};
  std::array<double, kTable> c_side = {0, 0.20, 0.40, 0.58, 0.75, 1.05, 1.25, 1.45, 1.50};
  std::array<double, kTable> c_yaw = {0, 0.05, 0.10, 0.14, 0.17, 0.20, 0.19, 0.12, 0};
  std::array<double, kTable> c_roll = {0, 0.03, 0.06, 0.09, 0.12, 0.17, 0.20, 0.24, 0.25};
};

// Loads in the body frame B (x forward, y left, z up) about the reference point.
struct AeroLoads {
  Eigen::Vector3d force_B = Eigen::Vector3d::Zero();   // N
  Eigen::Vector3d moment_B = Eigen::Vector3d::Zero();  // N m (roll x, pitch y = 0, yaw z)
  double relative_speed = 0.0;                         // |v_r|, m/s
  double relative_angle = 0.0;                         // rad, positive with wind from the left
};

// `air_velocity_B`: velocity of the air relative to the car in B, i.e. wind minus car velocity.
// Drag opposes the car's motion through the air; the side force pushes the car downwind; the
// centre of pressure lies ahead of the reference point, so the yaw moment turns the nose
// downwind; the roll moment (about the road-level point) lowers the downwind side.
AeroLoads ComputeAero(const AeroParams& params, const Eigen::Vector3d& air_velocity_B);

}  // namespace teleopsim::physics
