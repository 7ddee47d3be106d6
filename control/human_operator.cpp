#include "control/human_operator.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::control {

double HumanOperator::RoadWheel(double u) const {
  return std::clamp(u, -1.0, 1.0) * params_.max_road_wheel_rad;
}

double HumanOperator::Curvature(double u) const {
  return std::tan(RoadWheel(u)) / params_.wheelbase_m;
}

Pose2 HumanOperator::ReferencePose(const Pose2& X_WC, double lookahead_m, double u) const {
  const double kappa = Curvature(u);
  const double turn = kappa * lookahead_m;
  // the arc's end in the frame of C': sin(turn)/kappa ahead, (1 - cos(turn))/kappa to the left,
  // written in forms that stay exact as kappa -> 0
  const double half = 0.5 * turn;
  const double sinc = std::abs(half) < 1e-9 ? 1.0 : std::sin(half) / half;
  const double chord = lookahead_m * sinc;  // straight-line distance from C' to the arc's end
  const double bearing = X_WC.yaw + half;   // the chord points halfway through the turn
  return {X_WC.x + chord * std::cos(bearing), X_WC.y + chord * std::sin(bearing), X_WC.yaw + turn};
}

}  // namespace teleopsim::control
