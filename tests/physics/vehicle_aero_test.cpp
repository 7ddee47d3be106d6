// The aerodynamic loads as the car applies them (physics/vehicle.cpp, docs/design.md section
// 4.6): drag in a coast-down, and the loads on a car at rest in a steady wind.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/aero.h"
#include "physics/environment.h"
#include "physics/units.h"
#include "physics/vehicle.h"

namespace teleopsim::physics {
namespace {

using units::kGravity;
using units::kRadPerDeg;

constexpr double kDt = 1e-3;  // s, the plant step

// A coast-down from 100 km/h on the flat, nothing applied: the car slows by the drag and the
// rolling resistance, with the wheels' spin inertia added to the mass,
//   a = (0.5 rho Cd A v^2 + f_r m g) / (m + sum I_w / r^2)   (docs/design.md section 4.8: 0.33)
// over 1 s (v^2 taken as v0 v1, exact for a decay in v^2 alone). Measured 0.9997 of it; bound
// 2 % (drag is 55 % of a: no drag reads 0.45).
TEST(VehicleAero, CoastDownIsDragPlusRollingResistance) {
  constexpr double kTol = 0.02;
  const VehicleParams p;
  const Environment flat(1.0);
  Vehicle car(p, flat, kDt);
  car.Reset({.speed = 100.0 / 3.6});
  for (int k = 0; k < 500; ++k)  // 0.5 s: tyre deflections and suspension settle
    car.Step({});
  const double v0 = car.state().v_B.x();
  for (int k = 0; k < 1000; ++k)
    car.Step({});
  const double v1 = car.state().v_B.x();
  const double measured = (v0 - v1) / 1.0;
  const double radius =
      p.tyre.r0_m - car.StaticWheelLoads()[kFL] / p.tyre.vertical_stiffness_npm / 3.0;
  const double spin_mass =
      2.0 * (p.front.wheel_inertia_kgm2 + p.rear.wheel_inertia_kgm2) / (radius * radius);
  const double drag =
      0.5 * p.aero.air_density * p.aero.c_drag[0] * p.aero.frontal_area_m2 * v0 * v1;
  const double rolling = p.powertrain.rolling_resistance * p.mass_kg * kGravity;
  const double expected = (drag + rolling) / (p.mass_kg + spin_mass);
  EXPECT_NEAR(measured / expected, 1.0, kTol) << measured << " vs " << expected << " m/s^2";
}

// A car at rest meets a steady 20 m/s wind from 45 deg ahead on the left. In the first step the
// tyres carry nothing yet (no slip, no deflection), so the car's accelerations are the aero
// loads': drag and side force from the table over the mass, and the yaw moment of the two axle
// loads F / 2 + M / L (front) and F / 2 - M / L (rear) about the CG over the yaw inertia
// (docs/design.md section 4.6; the table's M is about the road point midway between the axles).
// Measured 0.991 (drag), 0.992 (side force) and 0.9995 (yaw) of these: the state reports the
// sprung body, whose CG sits 23 mm above the car's, and the road-level loads pitch and roll it a
// little; bound 2 %.
TEST(VehicleAero, FirstStepAcceleratesTheCarByTheTableLoads) {
  constexpr double kTol = 0.02;
  constexpr double kWind = 20.0;  // m/s
  const VehicleParams p;
  const double a = 45.0 * kRadPerDeg;
  // the air arrives from 45 deg left of the nose: it moves toward the rear right
  const Eigen::Vector2d wind_W(-kWind * std::cos(a), -kWind * std::sin(a));
  const Environment windy(1.0, 0.0, wind_W);
  Vehicle car(p, windy, kDt);
  car.Reset({});
  car.Step({});
  const VehicleState& s = car.state();
  // the table at 45 deg, a quarter of the way from the 40 to the 60 deg node
  ASSERT_EQ(p.aero.angle_deg[6], 40.0);
  ASSERT_EQ(p.aero.angle_deg[7], 60.0);
  auto at45 = [&](const std::array<double, AeroParams::kTable>& c) {
    return c[6] + 0.25 * (c[7] - c[6]);
  };
  const double qa = 0.5 * p.aero.air_density * p.aero.frontal_area_m2 * kWind * kWind;
  const double drag = qa * at45(p.aero.c_drag);
  const double side = qa * at45(p.aero.c_side);                      // toward -y
  const double yaw = qa * p.aero.ref_length_m * at45(p.aero.c_yaw);  // nose toward -y
  const double front = side / 2.0 + yaw / p.wheelbase();             // 434 N
  const double rear = side / 2.0 - yaw / p.wheelbase();              // 252 N
  const double moment = p.cg_to_front_m * front - p.cg_to_rear_m * rear;
  EXPECT_NEAR(-s.v_B.x() / kDt / (drag / p.mass_kg), 1.0, kTol);
  EXPECT_NEAR(-s.v_B.y() / kDt / (side / p.mass_kg), 1.0, kTol);
  EXPECT_NEAR(-s.omega_B.z() / kDt / (moment / p.yaw_inertia_kgm2), 1.0, kTol);
  EXPECT_NEAR(-s.aero_side_force / side, 1.0, 1e-9);
}

}  // namespace
}  // namespace teleopsim::physics
