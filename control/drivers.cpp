#include "control/drivers.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::control {

double LookaheadDriver::Steer(const physics::Track& track, const Pose2& X_WV, double speed,
                              double k1) {
  const double distance = k2_ * speed;
  const Eigen::Vector2d p_WL = Eigen::Vector2d(X_WV.x, X_WV.y) +
                               distance * Eigen::Vector2d(std::cos(X_WV.yaw), std::sin(X_WV.yaw));
  const physics::TrackProjection proj = track.ProjectNear(p_WL, X_WV.yaw, hint_);
  hint_ = proj.s;
  return std::clamp(-k1 * proj.lateral_m, -max_road_wheel_, max_road_wheel_);
}

double StanleyDriver::Steer(const physics::Track& track, const Pose2& X_WV, double speed,
                            double k) {
  const Eigen::Vector2d p_WF = Eigen::Vector2d(X_WV.x, X_WV.y) +
                               lf_ * Eigen::Vector2d(std::cos(X_WV.yaw), std::sin(X_WV.yaw));
  const physics::TrackProjection proj = track.ProjectNear(p_WF, X_WV.yaw, hint_);
  hint_ = proj.s;
  // the car left of the path (lateral > 0) or pointing left of it (heading error > 0) steers right
  const double delta =
      -proj.heading_error - std::atan(k * proj.lateral_m / std::max(speed, kMinSpeed));
  return std::clamp(delta, -max_road_wheel_, max_road_wheel_);
}

}  // namespace teleopsim::control
