#pragma once

#include <array>

#include "physics/vehicle_params.h"
#include "physics/vehicle_state.h"

namespace teleopsim::physics {

// The car's own longitudinal low-level control, every plant step (1 / dt Hz).
// | input  | acceleration request (m/s^2); per wheel spin (rad/s), contact-point speed along |
// |        | the wheel (m/s), rolling radius (m)                                             |
// | state  | per wheel traction-control and ABS torque limits                               |
// | output | per wheel drive and brake torque, N m                                           |
// The request maps to wheel torque through the nominal mass (an open-loop map: the speed
// controllers close the loop on top). Drive goes to the front wheels through an open
// differential, within the torque and power limits; brakes split by the balance. Traction control
// and ABS lower a wheel's torque while its wheel-speed slip exceeds the target, and let it rise
// again when the slip falls below.
class DriveControl {
 public:
  explicit DriveControl(const VehicleParams& params);

  struct Torques {
    std::array<double, kWheels> drive{};
    std::array<double, kWheels> brake{};
  };
  Torques Step(double accel_request, const std::array<double, kWheels>& omega,
               const std::array<double, kWheels>& v_wheel, double rolling_radius, double dt);
  void Reset();

 private:
  // lowers `limit` while `slip_excess` > 0, raises it toward `request` otherwise; returns the
  // torque to apply
  double Govern(double request, double slip_excess, double dt, double* limit) const;

  const VehicleParams params_;
  std::array<double, kWheels> drive_limit_{};
  std::array<double, kWheels> brake_limit_{};
};

}  // namespace teleopsim::physics
