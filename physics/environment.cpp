#include "physics/environment.h"

namespace teleopsim::physics {

Environment::Environment(double mu, double grade, const Eigen::Vector2d& wind_W)
    : mu_(mu),
      grade_(grade),
      wind_W_(wind_W),
      normal_W_(Eigen::Vector3d(-grade, 0.0, 1.0).normalized()) {}

Environment::Environment(const Track& track) : track_(&track) {}

double Environment::Project(const Eigen::Vector2d& p_W, double* s_hint) const {
  const TrackProjection proj =
      *s_hint < 0.0 ? track_->Project(p_W, 0.0) : track_->ProjectNear(p_W, 0.0, *s_hint);
  *s_hint = proj.s;
  return proj.s;
}

double Environment::Mu(const Eigen::Vector2d& p_W, double* s_hint) const {
  return track_ == nullptr ? mu_ : track_->MuAt(Project(p_W, s_hint));
}

Eigen::Vector2d Environment::Wind(const Eigen::Vector2d& p_W, double* s_hint) const {
  return track_ == nullptr ? wind_W_ : Eigen::Vector2d(track_->WindAt(Project(p_W, s_hint)));
}

}  // namespace teleopsim::physics
