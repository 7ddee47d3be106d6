#pragma once

#include "control/messages.h"

namespace teleopsim::control {

// The person at the control station in the human modes, at the operator rate (30 Hz). A steering
// value u in [-1, 1] (keyboard or gamepad, or a recorded input replayed) becomes
// - human-direct: the road-wheel command u * max_road_wheel, sent through the uplink as in
//   modes 1-6;
// - human-srpt: the reference pose X_Ref = P^C'_O + Delta P_joystick (paper eq. 6). The person
//   steers the look-ahead outline: Delta P is the end of a constant-curvature arc of length L_ind
//   (the decider's look-ahead distance) leaving the shown pose C' along its heading, with the
//   curvature u * kappa_max of the car's full steering lock, so the outline sits where the car
//   would be after L_ind at that steering and points along that arc.
struct HumanOperatorParams {
  double max_road_wheel_rad = 0.61;  // full steering lock of the road wheels, rad
  double wheelbase_m = 2.7;          // kappa_max = tan(max_road_wheel) / wheelbase, m
};

class HumanOperator {
 public:
  explicit HumanOperator(const HumanOperatorParams& params) : params_(params) {}

  // road-wheel angle command for steering value u (clamped to [-1, 1]), rad
  double RoadWheel(double u) const;
  // the reference pose L_ind ahead of the shown pose X_WC for steering value u
  Pose2 ReferencePose(const Pose2& X_WC, double lookahead_m, double u) const;
  // curvature of the arc for steering value u, 1/m
  double Curvature(double u) const;

 private:
  HumanOperatorParams params_;
};

}  // namespace teleopsim::control
