#include "control/speed_controller.h"

#include <algorithm>

namespace teleopsim::control {

double SpeedController::Step(double v_ref, double v, double dt) {
  const double error = v_ref - v;
  integral_ = std::clamp(integral_ + params_.ki * error * dt, -params_.integral_limit,
                         params_.integral_limit);
  return std::clamp(params_.kp * error + integral_, -params_.max_decel_mps2,
                    params_.max_accel_mps2);
}

}  // namespace teleopsim::control
