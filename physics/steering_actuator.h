#pragma once

namespace teleopsim::physics {

// Steering actuator at the steering wheel, 1 / dt Hz.
// | input  | steering-wheel angle command, rad                       |
// | state  | steering-wheel angle, rad                               |
// | output | angle moved toward the command at most rate * dt a step, |
// |        | within +-limit                                           |
class SteeringActuator {
 public:
  SteeringActuator(double rate_limit_radps, double angle_limit_rad)
      : rate_(rate_limit_radps), limit_(angle_limit_rad) {}

  double Step(double command, double dt);
  double angle() const { return angle_; }
  void Reset(double angle) { angle_ = angle; }

 private:
  double rate_;
  double limit_;
  double angle_ = 0.0;
};

}  // namespace teleopsim::physics
