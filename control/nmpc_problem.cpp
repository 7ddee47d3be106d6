#include "control/nmpc_problem.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "control/nmpc_model.h"

namespace teleopsim::control {
namespace {

using namespace nmpc_model;

constexpr double kInfinity = 1e19;  // Ipopt's default nlp_{lower,upper}_bound_inf
constexpr double kFullStep = 0.99;  // primal step size counted as a full Newton step

}  // namespace

NmpcProblem::NmpcProblem(const NmpcParams& params)
    : params_(params),
      n_(params.intervals),
      dt_(params.horizon_s / params.intervals),
      increments_(static_cast<std::size_t>(params.intervals)) {
  const auto nw = static_cast<std::size_t>(num_variables());
  const auto ng = static_cast<std::size_t>(num_constraints());
  for (NmpcIterate* it : {&start_, &solution_}) {
    it->w.assign(nw, 0.0);
    it->z_lower.assign(nw, 0.0);
    it->z_upper.assign(nw, 0.0);
    it->lambda.assign(ng, 0.0);
  }
}

void NmpcProblem::SetData(const NmpcMeasurement& measurement, const NmpcReference& reference) {
  x0_ = {measurement.X_WV.x, measurement.X_WV.y, measurement.X_WV.yaw, measurement.speed,
         measurement.road_wheel};
  yaw_rate_offset_ = measurement.yaw_rate_offset;
  lateral_velocity_ = measurement.lateral_velocity;
  inv_capacity_ = 1.0 / measurement.lateral_capacity;
  X_WR_ = reference.X_WR;
  v_ref_ = std::max(0.0, reference.v_ref);  // a negative limit would leave no feasible speed
  increments_valid_ = false;
}

NmpcProblem::State NmpcProblem::Step(const State& x, const Input& u) const {
  const ModelConstants c =
      Constants(params_, dt_, yaw_rate_offset_, lateral_velocity_, inv_capacity_);
  const PoseRate<double> local = LocalIncrement(c, x[kV], x[kDelta], u[0], u[1]);
  const double cos_yaw = std::cos(x[kYaw]);
  const double sin_yaw = std::sin(x[kYaw]);
  return {x[kX] + cos_yaw * local.x - sin_yaw * local.y,
          x[kY] + sin_yaw * local.x + cos_yaw * local.y, x[kYaw] + local.yaw, x[kV] + dt_ * u[1],
          x[kDelta] + dt_ * u[0]};
}

double NmpcProblem::GripShare(const NmpcIterate& plan) const {
  const ModelConstants c =
      Constants(params_, dt_, yaw_rate_offset_, lateral_velocity_, inv_capacity_);
  double share = 0.0;
  for (int k = 0; k < n_; ++k) {
    const double v = plan.w[StateIndex(k) + kV];
    const double accel_share = plan.w[StateIndex(k) + kAccel] * inv_capacity_;
    const double q = v * v * Geometry(c, plan.w[StateIndex(k) + kDelta]).curvature;
    share = std::max(share, std::abs(q) * inv_capacity_ * (1.0 + accel_share * accel_share));
  }
  return share;
}

void NmpcProblem::Shift(const NmpcIterate& from, int intervals, NmpcIterate* to) const {
  const auto copy_shifted = [&](const std::vector<double>& src, std::vector<double>* dst) {
    for (int k = 0; k <= n_; ++k) {
      const int node = std::min(k + intervals, n_);
      std::copy_n(src.begin() + StateIndex(node), kStates, dst->begin() + StateIndex(k));
      if (k < n_) {
        const int input = std::min(k + intervals, n_ - 1);
        std::copy_n(src.begin() + InputIndex(input), kInputs, dst->begin() + InputIndex(k));
      }
    }
  };
  copy_shifted(from.w, &to->w);
  // Nodes past the old horizon: the duplicated last input integrated, so their gaps start closed.
  for (int k = std::max(1, n_ - intervals + 1); k <= n_; ++k) {
    State x;
    Input u;
    std::copy_n(to->w.begin() + StateIndex(k - 1), kStates, x.begin());
    std::copy_n(to->w.begin() + InputIndex(k - 1), kInputs, u.begin());
    const State next = Step(x, u);
    std::copy(next.begin(), next.end(), to->w.begin() + StateIndex(k));
  }
  copy_shifted(from.z_lower, &to->z_lower);
  copy_shifted(from.z_upper, &to->z_upper);
  for (int j = 0; j <= n_; ++j) {
    const int block = std::min(j + intervals, n_);
    std::copy_n(from.lambda.begin() + kStates * block, kStates, to->lambda.begin() + kStates * j);
  }
}

void NmpcProblem::Rollout(const Input& u, NmpcIterate* to) const {
  State x = x0_;
  for (int k = 0; k <= n_; ++k) {
    std::copy(x.begin(), x.end(), to->w.begin() + StateIndex(k));
    if (k < n_) {
      std::copy(u.begin(), u.end(), to->w.begin() + InputIndex(k));
      x = Step(x, u);
    }
  }
  std::fill(to->z_lower.begin(), to->z_lower.end(), 0.0);
  std::fill(to->z_upper.begin(), to->z_upper.end(), 0.0);
  std::fill(to->lambda.begin(), to->lambda.end(), 0.0);
}

std::array<double, 2> NmpcProblem::PositionError(const double* x_terminal) const {
  const double cr = std::cos(X_WR_.yaw);
  const double sr = std::sin(X_WR_.yaw);
  const double dx = x_terminal[kX] - X_WR_.x;
  const double dy = x_terminal[kY] - X_WR_.y;
  return {cr * dx + sr * dy, -sr * dx + cr * dy};
}

double NmpcProblem::CourseError(const double* x_terminal) const {
  const double rear_ratio = params_.cg_to_rear_m / params_.wheelbase_m;
  return x_terminal[kYaw] + std::atan(rear_ratio * std::tan(x_terminal[kDelta])) - X_WR_.yaw;
}

double NmpcProblem::SpeedUpper(int k) const {
  return std::max(v_ref_, x0_[kV] - 0.5 * params_.max_decel_mps2 * dt_ * k);
}

double NmpcProblem::SpeedLower(int k) const {
  return std::min(0.0, x0_[kV] + 0.5 * params_.max_accel_mps2 * dt_ * k);
}

double NmpcProblem::SteerBound(int k) const {
  return std::max(params_.max_road_wheel_rad,
                  std::abs(x0_[kDelta]) - 0.5 * params_.max_steer_rate_radps * dt_ * k);
}

void NmpcProblem::Invalidate(bool new_x) {
  if (new_x) {
    increments_valid_ = false;
  }
}

bool NmpcProblem::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                               Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  n = num_variables();
  m = num_constraints();
  nnz_jac_g = kStates + kJacobianPerBlock * n_;
  nnz_h_lag = kHessianPerInterval * n_ + kTerminalHessian;
  index_style = C_STYLE;
  return true;
}

bool NmpcProblem::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u,
                                  Ipopt::Index m, Ipopt::Number* g_l, Ipopt::Number* g_u) {
  std::fill(x_l, x_l + num_variables(), -kInfinity);
  std::fill(x_u, x_u + num_variables(), kInfinity);
  for (int k = 1; k <= n_; ++k) {
    const int s = StateIndex(k);
    x_l[s + kV] = SpeedLower(k);
    x_u[s + kV] = SpeedUpper(k);
    x_l[s + kDelta] = -SteerBound(k);
    x_u[s + kDelta] = SteerBound(k);
  }
  for (int k = 0; k < n_; ++k) {
    const int s = StateIndex(k);
    x_l[s + kSteerRate] = -params_.max_steer_rate_radps;
    x_u[s + kSteerRate] = params_.max_steer_rate_radps;
    x_l[s + kAccel] = -params_.max_decel_mps2;
    x_u[s + kAccel] = params_.max_accel_mps2;
  }
  std::fill(g_l, g_l + m, 0.0);
  std::fill(g_u, g_u + m, 0.0);
  std::copy(x0_.begin(), x0_.end(), g_l);
  std::copy(x0_.begin(), x0_.end(), g_u);
  return true;
}

bool NmpcProblem::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z,
                                     Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index,
                                     bool init_lambda, Ipopt::Number* lambda) {
  deadline_hit_ = false;
  settled_ = false;
  iterations_ = 0;
  has_solution_ = false;
  if (init_x) {
    std::copy(start_.w.begin(), start_.w.end(), x);
  }
  if (init_z) {
    std::copy(start_.z_lower.begin(), start_.z_lower.end(), z_L);
    std::copy(start_.z_upper.begin(), start_.z_upper.end(), z_U);
  }
  if (init_lambda) {
    std::copy(start_.lambda.begin(), start_.lambda.end(), lambda);
  }
  return true;
}

bool NmpcProblem::eval_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                         Ipopt::Number& obj_value) {
  Invalidate(new_x);
  if (fail_evaluations_) {
    return false;
  }
  const NmpcParams& p = params_;
  double stage = 0.0;
  for (int k = 0; k < n_; ++k) {
    const int s = StateIndex(k);
    const double dv = x[StateIndex(k + 1) + kV] - v_ref_;
    stage += p.w_steer_rate * x[s + kSteerRate] * x[s + kSteerRate] +
             p.w_accel * x[s + kAccel] * x[s + kAccel] + p.w_speed * dv * dv;
  }
  const int t = StateIndex(n_);
  const auto [lon, lat] = PositionError(x + t);
  obj_value = dt_ * stage + p.w_lon * lon * lon + p.w_lat * lat * lat +
              2.0 * p.w_yaw * (1.0 - std::cos(CourseError(x + t)));
  return true;
}

bool NmpcProblem::eval_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                         Ipopt::Number* g) {
  Invalidate(new_x);
  if (fail_evaluations_) {
    return false;
  }
  EvaluateIncrements(x);
  std::copy_n(x, kStates, g);
  for (int k = 0; k < n_; ++k) {
    const int s = StateIndex(k);
    const int next = StateIndex(k + 1);
    const Increment& inc = increments_[static_cast<std::size_t>(k)];
    double* row = g + kStates * (k + 1);
    row[kX] = x[next + kX] - x[s + kX] - inc.value[0];
    row[kY] = x[next + kY] - x[s + kY] - inc.value[1];
    row[kYaw] = x[next + kYaw] - x[s + kYaw] - inc.value[2];
    row[kV] = x[next + kV] - x[s + kV] - dt_ * x[s + kAccel];
    row[kDelta] = x[next + kDelta] - x[s + kDelta] - dt_ * x[s + kSteerRate];
  }
  return true;
}

void NmpcProblem::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x,
                                    const Ipopt::Number* z_L, const Ipopt::Number* z_U,
                                    Ipopt::Index, const Ipopt::Number*, const Ipopt::Number* lambda,
                                    Ipopt::Number, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  if (x == nullptr || z_L == nullptr || z_U == nullptr || lambda == nullptr) {
    return;
  }
  std::copy_n(x, solution_.w.size(), solution_.w.begin());
  std::copy_n(z_L, solution_.z_lower.size(), solution_.z_lower.begin());
  std::copy_n(z_U, solution_.z_upper.size(), solution_.z_upper.begin());
  std::copy_n(lambda, solution_.lambda.size(), solution_.lambda.begin());
  has_solution_ = true;
}

bool NmpcProblem::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number,
                                        Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                        Ipopt::Number d_norm, Ipopt::Number, Ipopt::Number,
                                        Ipopt::Number alpha_pr, Ipopt::Index,
                                        const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  iterations_ = iter;
  // d_norm is the search direction that led to this iterate: taken in full (no line-search
  // cut), a small one means Newton's regime, where the next is far smaller still
  if (iter >= 1 && alpha_pr >= kFullStep && d_norm <= step_tolerance_) {
    settled_ = true;
    return false;
  }
  if (deadline_ != std::chrono::steady_clock::time_point::max() &&
      std::chrono::steady_clock::now() > deadline_) {
    deadline_hit_ = true;
    return false;
  }
  return true;
}

}  // namespace teleopsim::control