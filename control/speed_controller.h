#pragma once

namespace teleopsim::control {

// Vehicle-side speed controller, run every plant step (1 / dt Hz).
// | input  | reference speed V_ref, measured forward speed v, m/s |
// | state  | integral of the speed error, m                         |
// | output | acceleration request, m/s^2, within the bounds         |
// PI on the speed error; the integral is clamped (anti-windup) so a long saturation does not
// overshoot when it ends.
struct SpeedControllerParams {
  double kp = 1.5;              // 1/s: 1 m/s of error asks 1.5 m/s^2
  double ki = 0.4;              // 1/s^2
  double integral_limit = 2.0;  // largest integral contribution, m/s^2
  double max_accel_mps2 = 3.0;  // request bounds, m/s^2
  double max_decel_mps2 = 6.0;
};

class SpeedController {
 public:
  explicit SpeedController(const SpeedControllerParams& params) : params_(params) {}

  double Step(double v_ref, double v, double dt);
  void Reset() { integral_ = 0.0; }

 private:
  SpeedControllerParams params_;
  double integral_ = 0.0;  // ki * integral of the error, m/s^2
};

}  // namespace teleopsim::control
