#include "control/srpt_controller.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::control {

SrptController::SrptController(const SrptControllerParams& params, double plant_dt)
    : params_(params),
      dt_(plant_dt),
      steps_per_solve_(
          std::max<long>(1, std::lround(params.nmpc.horizon_s / params.nmpc.intervals / plant_dt))),
      nmpc_(params.nmpc),
      estimator_(params.estimator) {}

void SrptController::RecordInputs(NmpcInputLog* log) {
  log_ = log;
  if (log_ != nullptr)
    log_->params = params_.nmpc;
}

void SrptController::Reset() {
  nmpc_.Reset();
  estimator_.Reset();
  last_ = {};
  step_ = 0;
}

SrptController::Output SrptController::Step(const physics::VehicleState& state,
                                            const Command& newest) {
  // the steering sensor reads the steering wheel: the actuator's angle through the ratio, not
  // the road wheels after compliance, which the NMPC cannot command (it shows as a yaw offset)
  const double road_wheel = state.steer_wheel / params_.steer_ratio;
  estimator_.Update(state.v_B.x(), state.v_B.y(), state.omega_B.z(), road_wheel, dt_);
  Output out;
  if (step_++ % steps_per_solve_ == 0) {
    NmpcMeasurement& m = measurement_;
    m = {};
    m.X_WV = {state.p_WB.x(), state.p_WB.y(), state.yaw};
    m.speed = state.v_B.x();
    m.road_wheel = road_wheel;
    if (params_.estimate_disturbance) {
      m.yaw_rate_offset = estimator_.yaw_rate_offset();
      m.lateral_velocity = estimator_.lateral_velocity_offset();
      m.lateral_capacity = estimator_.lateral_capacity();
    }
    const NmpcReference reference{newest.X_WR, newest.v_ref};
    if (log_ != nullptr)
      log_->inputs.emplace_back(m, reference);
    last_ = nmpc_.Solve(m, reference);
    out.solve = &last_;
  }
  out.road_wheel_cmd = last_.road_wheel_cmd;
  out.accel_cmd = last_.accel_cmd;
  return out;
}

}  // namespace teleopsim::control
