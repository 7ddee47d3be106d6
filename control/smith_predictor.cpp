#include "control/smith_predictor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace teleopsim::control {
namespace {

// Times closer than this are the same instant: avoids zero-length steps from rounding, s.
constexpr double kTimeEps = 1e-9;

Pose2 Compose(const Pose2& X_AB, const Pose2& X_BC) {
  const double c = std::cos(X_AB.yaw);
  const double s = std::sin(X_AB.yaw);
  return {X_AB.x + c * X_BC.x - s * X_BC.y, X_AB.y + s * X_BC.x + c * X_BC.y, X_AB.yaw + X_BC.yaw};
}

Pose2 Inverse(const Pose2& X_AB) {
  const double c = std::cos(X_AB.yaw);
  const double s = std::sin(X_AB.yaw);
  return {-c * X_AB.x - s * X_AB.y, s * X_AB.x - c * X_AB.y, -X_AB.yaw};
}

// First grid point origin + k dt strictly after t (by more than kTimeEps).
double NextGridPoint(double origin, double dt, double t) {
  double k = std::floor((t - origin) / dt) + 1.0;
  if (origin + k * dt <= t + kTimeEps) {
    k += 1.0;
  }
  return origin + k * dt;
}

}  // namespace

SmithPredictor::SmithPredictor(const SmithPredictorParams& params) : params_(params) {
  if (!(params_.model_dt_s > 0.0) || !(params_.tau1_s >= 0.0) || !(params_.history_s > 0.0)) {
    throw std::invalid_argument("SmithPredictor: model_dt_s, history_s > 0 and tau1_s >= 0 needed");
  }
  Reset(0.0, KinematicState{}, 0.0, 0.0);
}

void SmithPredictor::Reset(double t, const KinematicState& start, double initial_road_wheel_cmd,
                           double v_ref) {
  model_ = start;
  model_t_ = t;
  grid_origin_ = t;
  t_committed_ = t;
  history_.clear();
  history_.push_back({t, start});
  commands_.clear();
  commands_.push_back({t, initial_road_wheel_cmd, v_ref});
}

void SmithPredictor::CommandSent(double t_sent, double road_wheel_cmd, double v_ref) {
  const double t_act = t_sent + params_.tau1_s;
  if (t_act < commands_.back().t_act || t_act < t_committed_ - kTimeEps) {
    throw std::invalid_argument(
        "SmithPredictor::CommandSent: commands must be sent in time order and not before the last "
        "Predict's t_now");
  }
  commands_.push_back({t_act, road_wheel_cmd, v_ref});
  // Nothing else can act before t_act, so the free model may run up to it: this keeps the buffers
  // bounded even if Predict is not called (the modes without the predictor).
  if (params_.reinitialise) {
    Trim(t_sent);
  } else {
    Integrate(grid_origin_, t_act, &model_t_, &model_, true);
    Trim(model_t_);
  }
}

Pose2 SmithPredictor::Predict(const StateFrame& delayed, double t_now) {
  const double t_p = t_now + params_.tau1_s;
  t_committed_ = std::max(t_committed_, t_p);
  if (params_.reinitialise) {
    model_ = {delayed.X_WV, delayed.speed, delayed.road_wheel};
    model_t_ = delayed.stamp;
    Integrate(delayed.stamp, t_p, &model_t_, &model_, false);
    Trim(t_committed_);
    return model_.X_WV;
  }
  Integrate(grid_origin_, t_p, &model_t_, &model_, true);
  Trim(model_t_);
  const Pose2 X_MfMp = Compose(Inverse(ModelPoseAt(delayed.stamp)), ModelPoseAt(t_p));
  return Compose(delayed.X_WV, X_MfMp);
}

std::size_t SmithPredictor::ActiveCommand(double t) const {
  const auto it = std::upper_bound(
      commands_.begin(), commands_.end(), t,
      [](double time, const ScheduledCommand& command) { return time < command.t_act; });
  return it == commands_.begin() ? 0 : static_cast<std::size_t>(it - commands_.begin()) - 1;
}

void SmithPredictor::Integrate(double grid_origin, double t_end, double* t, KinematicState* state,
                               bool record) {
  while (*t < t_end - kTimeEps) {
    const std::size_t i = ActiveCommand(*t);
    double t_next = std::min(NextGridPoint(grid_origin, params_.model_dt_s, *t), t_end);
    if (i + 1 < commands_.size()) {
      t_next = std::min(t_next, commands_[i + 1].t_act);
    }
    StepKinematic(params_.model, commands_[i].road_wheel, commands_[i].v_ref, t_next - *t, state);
    *t = t_next;
    if (record) {
      history_.push_back({*t, *state});
    }
  }
}

Pose2 SmithPredictor::ModelPoseAt(double t) const {
  if (t <= history_.front().t) {
    return history_.front().state.X_WV;
  }
  if (t >= history_.back().t) {
    return history_.back().state.X_WV;
  }
  const auto after =
      std::upper_bound(history_.begin(), history_.end(), t,
                       [](double time, const Sample& sample) { return time < sample.t; });
  // Re-integrate the partial step from the stored state before t: consistent with the model to its
  // integration accuracy, where interpolation would blur the actuator's kinks. Every acting time is
  // a stored step, so one command is in effect over it.
  const Sample& before = *(after - 1);
  const ScheduledCommand& command = commands_[ActiveCommand(before.t)];
  KinematicState state = before.state;
  StepKinematic(params_.model, command.road_wheel, command.v_ref, t - before.t, &state);
  return state.X_WV;
}

void SmithPredictor::Trim(double t_latest) {
  const double horizon = t_latest - params_.history_s;
  while (history_.size() >= 2 && history_[1].t <= horizon) {
    history_.pop_front();
  }
  while (commands_.size() >= 2 && commands_[1].t_act <= horizon) {
    commands_.pop_front();
  }
}

}  // namespace teleopsim::control
