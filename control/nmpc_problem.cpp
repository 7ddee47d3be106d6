#include "control/nmpc_problem.h"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <unsupported/Eigen/AutoDiff>

#include "control/grip_limit.h"
#include "control/nmpc_taylor.h"

namespace teleopsim::control {
namespace {

using namespace nmpc_ad;

constexpr double kInfinity = 1e19;  // Ipopt's default nlp_{lower,upper}_bound_inf
constexpr double kFullStep = 0.99;  // primal step size counted as a full Newton step
using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, kLocalArgs, 1>>;

struct ModelConstants {
  double dt = 0.0;                // s
  double rear_ratio = 0.0;        // lR / L
  double inv_wheelbase = 0.0;     // 1 / L, 1/m
  double yaw_rate_offset = 0.0;   // rad/s
  double lateral_velocity = 0.0;  // m/s
  double inv_capacity = 0.0;      // 1 / lateral-acceleration capacity, s^2/m (0: unlimited)
};

template <typename T>
struct SteerGeometry {
  T cos_slip;
  T sin_slip;
  T curvature;  // yaw' / v, 1/m
};

template <typename T>
struct PoseRate {
  T x;
  T y;
  T yaw;
};

// Every intermediate is stored as T: AutoDiff expressions kept as `auto` would dangle.
template <typename T>
SteerGeometry<T> Geometry(const ModelConstants& c, const T& delta) {
  using std::sqrt;
  using std::tan;
  const T tan_delta = tan(delta);
  const T tan_slip = c.rear_ratio * tan_delta;
  const T cos_slip = 1.0 / sqrt(1.0 + tan_slip * tan_slip);
  const T sin_slip = tan_slip * cos_slip;
  const T curvature = cos_slip * tan_delta * c.inv_wheelbase;
  return {cos_slip, sin_slip, curvature};
}

// The rates at a heading `offset` from the interval's initial yaw, in the frame of that yaw.
// The yaw rate of speed v on the steering geometry g, its lateral acceleration limited by the
// capacity; inv_capacity_lat is 1 / the capacity left beside the longitudinal acceleration.
template <typename T>
T YawRate(const ModelConstants& c, const T& v, const SteerGeometry<T>& g,
          const T& inv_capacity_lat) {
  const T kinematic = v * g.curvature;
  return kinematic * GripFactor(T(v * kinematic * inv_capacity_lat)) + c.yaw_rate_offset;
}

template <typename T>
PoseRate<T> Rate(const ModelConstants& c, const T& offset, const T& v, const SteerGeometry<T>& g,
                 const T& inv_capacity_lat) {
  using std::cos;
  using std::sin;
  const T cos_offset = cos(offset);
  const T sin_offset = sin(offset);
  const T x =
      v * (cos_offset * g.cos_slip - sin_offset * g.sin_slip) - c.lateral_velocity * sin_offset;
  const T y =
      v * (sin_offset * g.cos_slip + cos_offset * g.sin_slip) + c.lateral_velocity * cos_offset;
  return {x, y, YawRate(c, v, g, inv_capacity_lat)};
}

// One RK4 step's pose increment in the frame of the interval's initial yaw. v and delta are
// linear in time within the interval, so the stages' v and delta are exact and the geometry at
// the midpoint is shared by stages 2 and 3; stage 1 is at offset 0.
template <typename T>
PoseRate<T> LocalIncrement(const ModelConstants& c, const T& v, const T& delta, const T& steer_rate,
                           const T& accel) {
  const double h = c.dt;
  const T delta_mid = delta + 0.5 * h * steer_rate;
  const T delta_end = delta + h * steer_rate;
  const T v_mid = v + 0.5 * h * accel;
  const T v_end = v + h * accel;
  const SteerGeometry<T> g0 = Geometry(c, delta);
  const SteerGeometry<T> g_mid = Geometry(c, delta_mid);
  const SteerGeometry<T> g_end = Geometry(c, delta_end);
  // a soft friction circle: braking or driving at the capacity leaves half of it sideways
  const T accel_share = accel * c.inv_capacity;
  const T inv_capacity_lat = c.inv_capacity * (1.0 + accel_share * accel_share);
  const PoseRate<T> k1{v * g0.cos_slip, v * g0.sin_slip + c.lateral_velocity,
                       YawRate(c, v, g0, inv_capacity_lat)};
  const PoseRate<T> k2 = Rate(c, T(0.5 * h * k1.yaw), v_mid, g_mid, inv_capacity_lat);
  const PoseRate<T> k3 = Rate(c, T(0.5 * h * k2.yaw), v_mid, g_mid, inv_capacity_lat);
  const PoseRate<T> k4 = Rate(c, T(h * k3.yaw), v_end, g_end, inv_capacity_lat);
  const double w = h / 6.0;
  const T dx = w * (k1.x + 2.0 * k2.x + 2.0 * k3.x + k4.x);
  const T dy = w * (k1.y + 2.0 * k2.y + 2.0 * k3.y + k4.y);
  const T dyaw = w * (k1.yaw + 2.0 * k2.yaw + 2.0 * k3.yaw + k4.yaw);
  return {dx, dy, dyaw};
}

// The local increment at u = z + 1 (z = (yaw, v, delta, steer_rate, accel)), with derivatives.
PoseRate<Ad> AdIncrement(const ModelConstants& c, const double* u) {
  return LocalIncrement(c, Ad(u[0], kLocalArgs, 0), Ad(u[1], kLocalArgs, 1),
                        Ad(u[2], kLocalArgs, 2), Ad(u[3], kLocalArgs, 3));
}
PoseRate<Taylor2> Taylor2Increment(const ModelConstants& c, const double* u) {
  return LocalIncrement(c, Seed(u[0], 0), Seed(u[1], 1), Seed(u[2], 2), Seed(u[3], 3));
}

ModelConstants Constants(const NmpcParams& p, double dt, double yaw_rate_offset,
                         double lateral_velocity, double inv_capacity) {
  return {dt,
          p.cg_to_rear_m / p.wheelbase_m,
          1.0 / p.wheelbase_m,
          yaw_rate_offset,
          lateral_velocity,
          inv_capacity};
}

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

std::array<double, 2> NmpcProblem::SlipDerivatives(double delta) const {
  const double rho = params_.cg_to_rear_m / params_.wheelbase_m;
  const double t = std::tan(delta);
  const double sec2 = 1.0 + t * t;
  const double q = 1.0 + rho * rho * t * t;
  return {rho * sec2 / q, 2.0 * rho * (1.0 - rho * rho) * t * sec2 / (q * q)};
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
