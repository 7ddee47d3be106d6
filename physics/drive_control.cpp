#include "physics/drive_control.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::physics {
namespace {

constexpr double kSlipSpeedFloor = 1.0;  // m/s; wheel-speed slip is (R w - v) / max(|v|, this)
constexpr double kAbsMinSpeed = 2.0;     // m/s; below it the brakes act unmodulated
constexpr double kMinDriveOmega = 5.0;   // rad/s; the power limit is not applied below it
// Governor gains, tuned on the launch and brake maneuvers (mu 0.33-1.0): a slip error of 0.01
// trims ~250 N m at once and ~2000 N m/s over time; the limit recovers at 5000 N m/s.
constexpr double kProportional = 25e3;  // N m per unit slip
constexpr double kIntegral = 200e3;     // N m/s per unit slip
constexpr double kRecovery = 5e3;       // N m/s

}  // namespace

DriveControl::DriveControl(const VehicleParams& params) : params_(params) {
  Reset();
}

void DriveControl::Reset() {
  drive_limit_.fill(params_.powertrain.max_drive_torque_nm);
  brake_limit_.fill(params_.powertrain.max_brake_front_nm);
}

double DriveControl::Govern(double request, double slip_excess, double dt, double* limit) const {
  *limit = std::min(*limit, request);
  if (slip_excess > 0.0) {
    *limit = std::max(0.0, *limit - kIntegral * slip_excess * dt);
  } else {
    *limit = std::min(request, *limit + kRecovery * dt);
  }
  return std::clamp(*limit - kProportional * std::max(0.0, slip_excess), 0.0, request);
}

DriveControl::Torques DriveControl::Step(double accel_request,
                                         const std::array<double, kWheels>& omega,
                                         const std::array<double, kWheels>& v_wheel,
                                         double rolling_radius, double dt) {
  const PowertrainParams& pt = params_.powertrain;
  const double a = std::clamp(accel_request, -pt.max_decel_mps2, pt.max_accel_mps2);
  const double force = params_.mass_kg * a;  // N at the contact patches
  Torques out;
  if (force > 0.0) {
    // open differential: equal torque on both front wheels
    double total = std::min(force * rolling_radius, pt.max_drive_torque_nm);
    const double omega_front = 0.5 * (std::abs(omega[kFL]) + std::abs(omega[kFR]));
    if (omega_front > kMinDriveOmega)
      total = std::min(total, pt.max_power_w / omega_front);
    for (int w : {kFL, kFR}) {
      const double slip = (omega[w] * rolling_radius - v_wheel[w]) /
                          std::max(std::abs(v_wheel[w]), kSlipSpeedFloor);
      out.drive[w] = pt.traction_control
                         ? Govern(0.5 * total, slip - pt.slip_target, dt, &drive_limit_[w])
                         : 0.5 * total;
    }
  } else {
    drive_limit_.fill(pt.max_drive_torque_nm);
  }
  if (force < 0.0) {
    const double total = -force * rolling_radius;
    for (int w = 0; w < kWheels; ++w) {
      const bool front = w == kFL || w == kFR;
      const double share = front ? pt.brake_balance_front : 1.0 - pt.brake_balance_front;
      const double request =
          std::min(0.5 * share * total, front ? pt.max_brake_front_nm : pt.max_brake_rear_nm);
      const double v = v_wheel[w];
      if (pt.abs && v > kAbsMinSpeed) {
        const double slip = (omega[w] * rolling_radius - v) / v;
        out.brake[w] = Govern(request, -slip - pt.slip_target, dt, &brake_limit_[w]);
      } else {
        brake_limit_[w] = request;
        out.brake[w] = request;
      }
    }
  } else {
    brake_limit_.fill(pt.max_brake_front_nm);
  }
  return out;
}

}  // namespace teleopsim::physics
