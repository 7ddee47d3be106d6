#include "control/reference_pose_decider.h"

#include <algorithm>

namespace teleopsim::control {

double ReferencePoseDecider::LookaheadDistance(double speed, double tau) const {
  const double v = std::max(speed, 0.0);
  return v * tau + std::max(v * horizon_, lf_);
}

Pose2 ReferencePoseDecider::Decide(const physics::Track& track, const Pose2& X_WC, double speed,
                                   double tau) {
  const physics::TrackProjection c =
      track.ProjectNear(Eigen::Vector2d(X_WC.x, X_WC.y), X_WC.yaw, hint_);
  hint_ = c.s;
  // past the end of the track the reference runs on along the last heading, so the car drives
  // through the finish instead of stopping at it
  const double s_d = c.s + LookaheadDistance(speed, tau);
  const physics::CenterlinePoint d = track.At(s_d);
  const Eigen::Vector2d p_WD = d.p_W + std::max(0.0, s_d - track.length()) * d.tangent_W;
  return {p_WD.x(), p_WD.y(), d.heading};
}

}  // namespace teleopsim::control
