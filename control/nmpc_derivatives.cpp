#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <unsupported/Eigen/AutoDiff>

#include "control/nmpc_model.h"
#include "control/nmpc_problem.h"
#include "control/nmpc_taylor.h"

// The NLP's exact derivatives (docs/design.md section 7.4): the cost's gradient and Hessian in
// closed form, each shooting increment's Jacobian by forward AutoDiff and its Hessian by the
// second-order forward mode of nmpc_taylor.h.
namespace teleopsim::control {
namespace {

using namespace nmpc_ad;
using namespace nmpc_model;

using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, kLocalArgs, 1>>;

// The local increment at u = z + 1 (z = (yaw, v, delta, steer_rate, accel)), with derivatives.
PoseRate<Ad> AdIncrement(const ModelConstants& c, const double* u) {
  return LocalIncrement(c, Ad(u[0], kLocalArgs, 0), Ad(u[1], kLocalArgs, 1),
                        Ad(u[2], kLocalArgs, 2), Ad(u[3], kLocalArgs, 3));
}
PoseRate<Taylor2> Taylor2Increment(const ModelConstants& c, const double* u) {
  return LocalIncrement(c, Seed(u[0], 0), Seed(u[1], 1), Seed(u[2], 2), Seed(u[3], 3));
}

}  // namespace

std::array<double, 2> NmpcProblem::SlipDerivatives(double delta) const {
  const double rho = params_.cg_to_rear_m / params_.wheelbase_m;
  const double t = std::tan(delta);
  const double sec2 = 1.0 + t * t;
  const double q = 1.0 + rho * rho * t * t;
  return {rho * sec2 / q, 2.0 * rho * (1.0 - rho * rho) * t * sec2 / (q * q)};
}

void NmpcProblem::EvaluateIncrements(const double* w) {
  if (increments_valid_) {
    return;
  }
  const ModelConstants c =
      Constants(params_, dt_, yaw_rate_offset_, lateral_velocity_, inv_capacity_);
  for (int k = 0; k < n_; ++k) {
    const double* z = w + StateIndex(k) + kYaw;
    const PoseRate<Ad> local = AdIncrement(c, z + 1);
    const double cos_yaw = std::cos(z[0]);
    const double sin_yaw = std::sin(z[0]);
    Increment& inc = increments_[static_cast<std::size_t>(k)];
    inc.value = {cos_yaw * local.x.value() - sin_yaw * local.y.value(),
                 sin_yaw * local.x.value() + cos_yaw * local.y.value(), local.yaw.value()};
    // d/d yaw rotates the position increment by 90 degrees; the yaw increment is yaw-free.
    inc.jacobian[0][0] = -inc.value[1];
    inc.jacobian[1][0] = inc.value[0];
    inc.jacobian[2][0] = 0.0;
    for (int i = 0; i < kLocalArgs; ++i) {
      const double dx = local.x.derivatives()[i];
      const double dy = local.y.derivatives()[i];
      inc.jacobian[0][i + 1] = cos_yaw * dx - sin_yaw * dy;
      inc.jacobian[1][i + 1] = sin_yaw * dx + cos_yaw * dy;
      inc.jacobian[2][i + 1] = local.yaw.derivatives()[i];
    }
  }
  increments_valid_ = true;
}

bool NmpcProblem::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool new_x,
                              Ipopt::Number* grad_f) {
  Invalidate(new_x);
  if (fail_evaluations_) {
    return false;
  }
  const NmpcParams& p = params_;
  std::fill(grad_f, grad_f + num_variables(), 0.0);
  for (int k = 0; k < n_; ++k) {
    const int s = StateIndex(k);
    grad_f[s + kSteerRate] = 2.0 * dt_ * p.w_steer_rate * x[s + kSteerRate];
    grad_f[s + kAccel] = 2.0 * dt_ * p.w_accel * x[s + kAccel];
    const int next = StateIndex(k + 1) + kV;
    grad_f[next] = 2.0 * dt_ * p.w_speed * (x[next] - v_ref_);
  }
  const int t = StateIndex(n_);
  const double cr = std::cos(X_WR_.yaw);
  const double sr = std::sin(X_WR_.yaw);
  const auto [lon, lat] = PositionError(x + t);
  grad_f[t + kX] = 2.0 * (p.w_lon * lon * cr - p.w_lat * lat * sr);
  grad_f[t + kY] = 2.0 * (p.w_lon * lon * sr + p.w_lat * lat * cr);
  const double heading = 2.0 * p.w_yaw * std::sin(CourseError(x + t));
  grad_f[t + kYaw] = heading;
  grad_f[t + kDelta] = heading * SlipDerivatives(x[t + kDelta])[0];
  return true;
}

bool NmpcProblem::eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                             Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                             Ipopt::Number* values) {
  Invalidate(new_x);
  if (values == nullptr) {
    int e = 0;
    for (int i = 0; i < kStates; ++i) {
      iRow[e] = i;
      jCol[e] = i;
      ++e;
    }
    // Gap block k + 1: all of (x_k, u_k, x_{k+1}), contiguous in w, row by row.
    for (int k = 0; k < n_; ++k) {
      for (int row = 0; row < kStates; ++row) {
        for (int col = 0; col < kBlockColumns; ++col) {
          iRow[e] = kStates * (k + 1) + row;
          jCol[e] = StateIndex(k) + col;
          ++e;
        }
      }
    }
    return true;
  }
  if (fail_evaluations_) {
    return false;
  }
  EvaluateIncrements(x);
  // Same order as the structure above.
  double* v = values;
  std::fill_n(v, kStates, 1.0);
  v += kStates;
  for (int k = 0; k < n_; ++k) {
    const Increment& inc = increments_[static_cast<std::size_t>(k)];
    std::fill_n(v, kJacobianPerBlock, 0.0);
    const auto row = [&](int r) { return v + r * kBlockColumns; };
    for (int r = 0; r < kStates; ++r) {
      row(r)[r] = -1.0;           // x_k
      row(r)[kStride + r] = 1.0;  // x_{k+1}
    }
    for (int r = 0; r < 3; ++r) {
      for (int i = 0; i < kFree; ++i) {
        row(r)[kYaw + i] -= inc.jacobian[r][i];
      }
    }
    row(kV)[kAccel] = -dt_;
    row(kDelta)[kSteerRate] = -dt_;
    v += kJacobianPerBlock;
  }
  return true;
}

bool NmpcProblem::eval_h(Ipopt::Index, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
                         Ipopt::Index, const Ipopt::Number* lambda, bool, Ipopt::Index,
                         Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  Invalidate(new_x);
  const int t = StateIndex(n_);
  if (values == nullptr) {
    int e = 0;
    for (int k = 0; k < n_; ++k) {
      const int b = StateIndex(k) + kYaw;
      for (int i = 0; i < kFree; ++i) {
        for (int j = 0; j <= i; ++j) {
          iRow[e] = b + i;
          jCol[e] = b + j;
          ++e;
        }
      }
    }
    const int terminal[kTerminalHessian][2] = {
        {kX, kX}, {kY, kX}, {kY, kY}, {kYaw, kYaw}, {kV, kV}, {kDelta, kYaw}, {kDelta, kDelta}};
    for (const auto& rc : terminal) {
      iRow[e] = t + rc[0];
      jCol[e] = t + rc[1];
      ++e;
    }
    return true;
  }
  if (fail_evaluations_) {
    return false;
  }
  const NmpcParams& p = params_;
  const ModelConstants c =
      Constants(params_, dt_, yaw_rate_offset_, lateral_velocity_, inv_capacity_);
  static_assert(kLocalArgs + 1 == kFree && Pair(kFree, 0) == kHessianPerInterval);
  double* v = values;
  for (int k = 0; k < n_; ++k) {
    const double* z = x + StateIndex(k) + kYaw;
    const PoseRate<Taylor2> local = Taylor2Increment(c, z + 1);
    // The gap is x_{k+1} - x_k - increment: its Lagrangian term carries -lambda, whose position
    // part is rotated into the frame of the interval's initial yaw (z[0]). With weights W there,
    // W . local increment has the yaw derivatives -W . local and (W_y, -W_x) . d local / d u.
    const double* l = lambda + kStates * (k + 1);
    const double cos_yaw = std::cos(z[0]);
    const double sin_yaw = std::sin(z[0]);
    const double wx = -(cos_yaw * l[kX] + sin_yaw * l[kY]);
    const double wy = sin_yaw * l[kX] - cos_yaw * l[kY];
    const double wyaw = -l[kYaw];
    v[Pair(0, 0)] = -(wx * local.x.value + wy * local.y.value);
    for (std::size_t i = 0; i < kLocalArgs; ++i) {
      v[Pair(i + 1, 0)] = wy * local.x.gradient[i] - wx * local.y.gradient[i];
      for (std::size_t j = 0; j <= i; ++j) {
        const std::size_t e = Pair(i, j);
        v[Pair(i + 1, j + 1)] =
            wx * local.x.hessian[e] + wy * local.y.hessian[e] + wyaw * local.yaw.hessian[e];
      }
    }
    // Cost: input effort on this interval, speed at node k (node 0 is fixed: no term).
    constexpr std::size_t kRate = kSteerRate - kYaw;
    constexpr std::size_t kAcc = kAccel - kYaw;
    constexpr std::size_t kSpeed = kV - kYaw;
    v[Pair(kRate, kRate)] += obj_factor * 2.0 * dt_ * p.w_steer_rate;
    v[Pair(kAcc, kAcc)] += obj_factor * 2.0 * dt_ * p.w_accel;
    if (k > 0) {
      v[Pair(kSpeed, kSpeed)] += obj_factor * 2.0 * dt_ * p.w_speed;
    }
    v += kHessianPerInterval;
  }
  const double cr = std::cos(X_WR_.yaw);
  const double sr = std::sin(X_WR_.yaw);
  *v++ = obj_factor * 2.0 * (p.w_lon * cr * cr + p.w_lat * sr * sr);
  *v++ = obj_factor * 2.0 * (p.w_lon - p.w_lat) * cr * sr;
  *v++ = obj_factor * 2.0 * (p.w_lon * sr * sr + p.w_lat * cr * cr);
  const double phi = CourseError(x + t);
  const std::array<double, 2> slip = SlipDerivatives(x[t + kDelta]);
  const double heading = obj_factor * 2.0 * p.w_yaw;
  *v++ = heading * std::cos(phi);
  *v++ = obj_factor * 2.0 * dt_ * p.w_speed;
  *v++ = heading * std::cos(phi) * slip[0];
  *v++ = heading * (std::cos(phi) * slip[0] * slip[0] + std::sin(phi) * slip[1]);
  return true;
}

}  // namespace teleopsim::control
