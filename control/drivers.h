#pragma once

#include "control/messages.h"
#include "physics/track.h"

namespace teleopsim::control {

// The operator-side driver models of the paper (section II-B), each run at the operator rate
// (30 Hz) on the pose it is shown (delayed, predicted or true, by mode) and the mission plan
// (the whole track). Output: road-wheel steering angle, rad, left positive. Sign convention: the
// track's lateral offset is positive left of the centreline and the heading error is the
// vehicle's heading minus the centreline's.

// Lookahead driver H1 (paper eqs. lookaheadDriverModel1-2): delta = -k1 * dy_L, with dy_L the
// cross-track error of the point k2 * Vx ahead of the CG along the vehicle's heading.
// | input  | pose X_WV, speed Vx; gain k1 (rad/m), look-ahead time k2 (s) |
// | state  | arc-length hint of the look-ahead point's projection           |
// | output | road-wheel angle, within +-max_road_wheel                      |
class LookaheadDriver {
 public:
  LookaheadDriver(double k2_s, double max_road_wheel_rad)
      : k2_(k2_s), max_road_wheel_(max_road_wheel_rad) {}
  double Steer(const physics::Track& track, const Pose2& X_WV, double speed, double k1);
  void Reset(double s) { hint_ = s; }

 private:
  double k2_;
  double max_road_wheel_;
  double hint_ = 0.0;
};

// Stanley driver H2 (paper eq. stanley, Thrun et al. 2006) at the front axle:
// delta = dpsi + atan(k dy_F / Vx), saturated at +-delta_max, where dpsi turns the car onto the
// nearest segment's heading and the atan term steers the front axle toward the path.
// | input  | pose X_WV, speed Vx; gain k (-), CG-to-front-axle distance lF |
// | state  | arc-length hint of the front axle's projection                  |
// | output | road-wheel angle, within +-max_road_wheel                       |
class StanleyDriver {
 public:
  StanleyDriver(double cg_to_front_m, double max_road_wheel_rad)
      : lf_(cg_to_front_m), max_road_wheel_(max_road_wheel_rad) {}
  double Steer(const physics::Track& track, const Pose2& X_WV, double speed, double k);
  void Reset(double s) { hint_ = s; }

  // below this speed the atan term uses it, so a stopped car is not asked for a full lock
  static constexpr double kMinSpeed = 1.0;  // m/s

 private:
  double lf_;
  double max_road_wheel_;
  double hint_ = 0.0;
};

}  // namespace teleopsim::control
