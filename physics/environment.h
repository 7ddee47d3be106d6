#pragma once

#include <Eigen/Core>

#include "physics/track.h"

namespace teleopsim::physics {

// What the car drives on and through: a ground plane, the road friction and the wind. With a
// track, mu and the gusts come from the track at the projection of the query point (the caller
// keeps a hint per query point so projections follow the car); without one they are uniform.
class Environment {
 public:
  // uniform surface: friction `mu`, plane rising `grade` (rise/run) toward +x, constant wind
  explicit Environment(double mu = 1.0, double grade = 0.0,
                       const Eigen::Vector2d& wind_W = Eigen::Vector2d::Zero());
  // the track's mu map and gusts on flat ground; `track` must outlive the environment
  explicit Environment(const Track& track);

  // unit normal of the ground plane (through the origin) in W
  const Eigen::Vector3d& ground_normal_W() const { return normal_W_; }
  // height of the ground above z = 0 at a horizontal point, m
  double GroundHeight(const Eigen::Vector2d& p_W) const { return grade_ * p_W.x(); }
  // peak tyre-road friction at a world point; `s_hint` is the query's previous arc length (in/out)
  double Mu(const Eigen::Vector2d& p_W, double* s_hint) const;
  // wind velocity at a world point, m/s
  Eigen::Vector2d Wind(const Eigen::Vector2d& p_W, double* s_hint) const;
  const Track* track() const { return track_; }

 private:
  double Project(const Eigen::Vector2d& p_W, double* s_hint) const;

  const Track* track_ = nullptr;
  double mu_ = 1.0;
  double grade_ = 0.0;
  Eigen::Vector2d wind_W_ = Eigen::Vector2d::Zero();
  Eigen::Vector3d normal_W_ = Eigen::Vector3d::UnitZ();
};

// An arc-length hint not yet set: the first projection searches the whole track.
inline constexpr double kNoHint = -1.0;

}  // namespace teleopsim::physics
