#include "physics/steering_actuator.h"

#include <algorithm>

namespace teleopsim::physics {

double SteeringActuator::Step(double command, double dt) {
  const double target = std::clamp(command, -limit_, limit_);
  const double max_move = rate_ * dt;
  angle_ += std::clamp(target - angle_, -max_move, max_move);
  return angle_;
}

}  // namespace teleopsim::physics
