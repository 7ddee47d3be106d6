#pragma once

#include "control/messages.h"
#include "physics/track.h"

namespace teleopsim::control {

// The SRPT operator model (paper section II-C, eq. lookaheaDistance), at the operator rate
// (30 Hz):
// | input  | the pose shown (the newest delayed frame C'), its speed Vx, the round-trip delay   |
// |        | tau = tau1 + tau2 (tau2: the frame's age), the mission plan (the whole track)      |
// | state  | arc-length hint of C                                                              |
// | output | the global reference pose of D: L_ind = Vx tau + max(Vx dt_H, lF) ahead of the    |
// |        | closest centreline point C (the paper's second variant, X_Ref = P^D_O)             |
class ReferencePoseDecider {
 public:
  ReferencePoseDecider(double horizon_s, double cg_to_front_m)
      : horizon_(horizon_s), lf_(cg_to_front_m) {}

  Pose2 Decide(const physics::Track& track, const Pose2& X_WC, double speed, double tau);
  void Reset(double s) { hint_ = s; }
  // L_ind of the paper, m
  double LookaheadDistance(double speed, double tau) const;

 private:
  double horizon_;
  double lf_;
  double hint_ = 0.0;
};

}  // namespace teleopsim::control
