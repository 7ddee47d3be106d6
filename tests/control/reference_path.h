#pragma once
// A path from its curvature profile, for the NMPC's tests and benchmark: references ahead on it,
// and the kinematic car's steady state on a circle.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include "control/messages.h"

namespace teleopsim::control::testing_path {

// Integrated by the midpoint rule every `step_m`; poses carry the tangent heading (the CG's
// course when the car follows the path).
class ReferencePath {
 public:
  ReferencePath(const std::function<double(double)>& curvature, double length_m,
                const Pose2& start = {}, double step_m = 0.01)
      : step_(step_m) {
    Pose2 p = start;
    poses_.push_back(p);
    for (double s = 0.0; s < length_m; s += step_) {
      const double k_mid = curvature(s + 0.5 * step_);
      const double yaw_mid = p.yaw + 0.5 * step_ * k_mid;
      p.x += step_ * std::cos(yaw_mid);
      p.y += step_ * std::sin(yaw_mid);
      p.yaw += step_ * k_mid;
      poses_.push_back(p);
    }
  }

  // Closest sample within 20 m of the hint.
  std::size_t Closest(const Pose2& X, std::size_t hint) const {
    const auto window = static_cast<std::size_t>(20.0 / step_);
    const std::size_t lo = hint > window ? hint - window : 0;
    const std::size_t hi = std::min(poses_.size(), hint + window);
    std::size_t best = lo;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = lo; i < hi; ++i) {
      const double d = std::hypot(poses_[i].x - X.x, poses_[i].y - X.y);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    return best;
  }

  const Pose2& back() const { return poses_.back(); }

  // Signed lateral offset of X from sample i, left positive.
  double CrossTrack(const Pose2& X, std::size_t i) const {
    const Pose2& p = poses_[i];
    return -std::sin(p.yaw) * (X.x - p.x) + std::cos(p.yaw) * (X.y - p.y);
  }

  // The reference-pose decider without delay: `distance_m` ahead of the closest sample.
  Pose2 Reference(std::size_t closest, double distance_m) const {
    const auto ahead = static_cast<std::size_t>(std::lround(distance_m / step_));
    return poses_[std::min(poses_.size() - 1, closest + ahead)];
  }

 private:
  double step_;
  std::vector<Pose2> poses_;
};

// Steady state of the kinematic single track on a circle of radius R: road-wheel angle and CG
// slip angle. CG curvature = cos(beta) tan(delta) / L = 1 / R, with tan(beta) = (lR / L)
// tan(delta).
inline std::pair<double, double> SteadyTurn(double wheelbase_m, double cg_to_rear_m,
                                            double radius) {
  const double rho = cg_to_rear_m / wheelbase_m;
  double t = wheelbase_m / radius;
  for (int i = 0; i < 50; ++i)
    t = wheelbase_m / radius * std::sqrt(1.0 + rho * rho * t * t);
  return {std::atan(t), std::atan(rho * t)};
}

}  // namespace teleopsim::control::testing_path
