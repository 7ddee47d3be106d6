#pragma once

#include <IpTNLP.hpp>
#include <array>
#include <chrono>
#include <vector>

#include "control/nmpc.h"

namespace teleopsim::control {

// A primal-dual point of the NLP (Ipopt's x, z_L, z_U, lambda).
struct NmpcIterate {
  std::vector<double> w;        // decision vector, layout in NmpcProblem
  std::vector<double> z_lower;  // lower-bound multipliers, one per variable
  std::vector<double> z_upper;  // upper-bound multipliers, one per variable
  std::vector<double> lambda;   // constraint multipliers
};

// The NMPC's NLP as an Ipopt TNLP (docs/design.md section 7.4), multiple shooting over N
// intervals of h = horizon / N.
//
// Variables w = [x_0, u_0, x_1, u_1, ..., x_{N-1}, u_{N-1}, x_N], 7 N + 5 (355 for N = 50):
//   node state x = [X, Y, yaw, v, delta] (CG pose in W, CG speed, road-wheel angle),
//   interval input u = [delta_rate, a], held over the interval.
// Constraints, 5 (N + 1) (255): block 0 is x_0 = measured state; block j >= 1 is the shooting gap
//   x_j - F(x_{j-1}, u_{j-1}) = 0. With this sign every block's x_j enters with +I, so a shifted
//   warm start shifts the multipliers block by block, block 0 taking old block 1.
// Model: kinematic single track at the CG with the estimated constant disturbances d_r, d_vy:
//   tan(beta) = lR tan(delta) / L, cos(beta) = 1 / sqrt(1 + tan^2(beta)) (no atan: AutoDiff);
//   X' = v cos(yaw + beta) - d_vy sin(yaw), Y' = v sin(yaw + beta) + d_vy cos(yaw),
//   yaw' = v kappa GripFactor(v^2 kappa / a_lat) + d_r, kappa = cos(beta) tan(delta) / L,
//   v' = a, delta' = delta_rate: the lateral acceleration saturates at the estimated capacity
//   (grip_limit.h), a_lat = a_max / (1 + (a / a_max)^2) a soft friction circle; a_max = infinity
//   is the plain kinematic model.
//   F is one RK4 step per interval: v and delta are linear in time (exact); at the model's
//   extremes (31 deg steer, full rate and acceleration, 26 km/h) the pose's local error is
//   6e-10 m per interval where RK2 gives 2e-5 m (~1 mm over the horizon), for 4 model
//   evaluations instead of 2.
// Bounds: |delta_rate| <= max rate, a in [-max_decel, max_accel]; at nodes k >= 1,
//   0 <= v <= V_ref and |delta| <= max. A measured state outside them (v_0 above a lowered V_ref)
//   would make these infeasible, so they relax to a ramp from the measured value at half the
//   available rate, max(V_ref, v_0 - max_decel t_k / 2), which leaves the plan an interior.
// Cost: h sum_k (w_dd delta_rate_k^2 + w_a a_k^2) + h sum_{k>=1} w_v (v_k - V_ref)^2 + terminal
//   w_lon e_lon^2 + w_lat e_lat^2 + 2 w_yaw (1 - cos(yaw_N + beta(delta_N) - yaw_ref)), the
//   position error split in the reference's frame; the heading term is smooth, 2 pi periodic and
//   compares the CG's course (the model's direction of travel) with the reference heading, which
//   is a path tangent: comparing the yaw would pay for the kinematic slip (8 deg on R 10 m) and
//   push a cornering car ~0.4 m outward.
// Derivatives (nmpc_derivatives.cpp): the increment F - x depends nonlinearly only on
// z = (yaw, v, delta, delta_rate, a) of its interval (contiguous in w), and on the yaw only
// through a rotation of the increment in the frame of that yaw, a function of the other four.
// That local increment's Jacobian comes from fixed-size Eigen forward AutoDiff, its Hessians from
// a second-order forward mode (exact to rounding), both rotated into the 3 x 5 Jacobian and the
// 5 x 5 Hessian of the multiplier-weighted increment; the cost's derivatives are in closed form.
// Evaluations are cached per point (Ipopt's new_x): eval_g already computes the increments with
// their Jacobians, since Ipopt asks for the Jacobian at every point whose constraints it keeps
// (the start and each accepted trial point), so eval_g and eval_jac_g at one point share one
// AutoDiff pass.
class NmpcProblem final : public Ipopt::TNLP {
 public:
  static constexpr int kStates = 5;
  static constexpr int kInputs = 2;
  static constexpr int kStride = kStates + kInputs;  // variables per interval
  // Offsets within a node's stride.
  static constexpr int kX = 0;
  static constexpr int kY = 1;
  static constexpr int kYaw = 2;
  static constexpr int kV = 3;
  static constexpr int kDelta = 4;
  static constexpr int kSteerRate = 5;
  static constexpr int kAccel = 6;
  using State = std::array<double, kStates>;
  using Input = std::array<double, kInputs>;

  explicit NmpcProblem(const NmpcParams& params);

  int intervals() const { return n_; }
  double dt() const { return dt_; }
  int num_variables() const { return kStride * n_ + kStates; }
  int num_constraints() const { return kStates * (n_ + 1); }
  // Index in w of node k's state (k = 0..N) and of interval k's input (k = 0..N-1).
  static int StateIndex(int k) { return kStride * k; }
  static int InputIndex(int k) { return kStride * k + kStates; }

  // The data of the next solve: measured state and disturbances, reference, speed limit.
  void SetData(const NmpcMeasurement& measurement, const NmpcReference& reference);
  const State& initial_state() const { return x0_; }

  // One interval of the prediction model from x with u (the data's disturbances).
  State Step(const State& x, const Input& u) const;

  // `from` shifted by `intervals`: the last input and multipliers duplicated, the nodes past the
  // old horizon integrated with that input (duplicating the last node would open a gap of v h).
  void Shift(const NmpcIterate& from, int intervals, NmpcIterate* to) const;
  // The largest share of the lateral capacity the plan asks for: the argument of the model's
  // GripFactor at the start of each interval (0 without a capacity estimate).
  double GripShare(const NmpcIterate& plan) const;
  // The initial state rolled out with constant inputs u (each node exact), zero multipliers.
  void Rollout(const Input& u, NmpcIterate* to) const;

  // Ipopt starts from start() (multipliers only when warm_start_init_point is yes); a finished
  // solve stores its final iterate in solution() (has_solution: this solve got that far).
  NmpcIterate& start() { return start_; }
  const NmpcIterate& solution() const { return solution_; }
  bool has_solution() const { return has_solution_; }

  // Realtime mode: the intermediate callback stops Ipopt past this instant (max(): never).
  void set_deadline(std::chrono::steady_clock::time_point deadline) { deadline_ = deadline; }
  bool deadline_hit() const { return deadline_hit_; }
  // Stop once an iteration's primal step (max norm) is at most this (0: never).
  void set_step_tolerance(double tolerance) { step_tolerance_ = tolerance; }
  bool settled() const { return settled_; }
  // Ipopt iterations of the last solve.
  int iterations() const { return iterations_; }
  // Test hook: every evaluation reports failure, so Ipopt fails.
  void set_fail_evaluations(bool fail) { fail_evaluations_ = fail; }

  // Ipopt::TNLP.
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
              Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele_jac, Ipopt::Index* iRow, Ipopt::Index* jCol,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess,
              Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization_size,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

 private:
  static constexpr int kFree = 5;  // nonlinear arguments z of an interval's increment
  // A gap block's Jacobian is declared dense over (x_k, u_k, x_{k+1}), contiguous in w, though
  // only 26 of its 60 entries can be non-zero: MUMPS then amalgamates whole stages, ~100 fronts
  // per factorisation where the exact pattern gave ~400 of 1-2 unknowns, whose fixed costs
  // dominated (measured: a warm solve 1.18 -> 0.76 ms, the same plans within 1e-9 m).
  static constexpr int kBlockColumns = kStride + kStates;
  static constexpr int kJacobianPerBlock = kStates * kBlockColumns;
  static constexpr int kHessianPerInterval = kFree * (kFree + 1) / 2;
  static constexpr int kTerminalHessian = 7;

  // The pose increment of an interval (X, Y, yaw) and its Jacobian in z.
  struct Increment {
    std::array<double, 3> value;
    std::array<std::array<double, kFree>, 3> jacobian;  // [output][z]
  };

  void Invalidate(bool new_x);
  // Fills increments_ (values and Jacobians) at w unless cached.
  void EvaluateIncrements(const double* w);
  // Terminal position error in the reference's frame: longitudinal, lateral, m.
  std::array<double, 2> PositionError(const double* x_terminal) const;
  // Terminal course (yaw + beta(delta)) minus the reference heading, rad.
  double CourseError(const double* x_terminal) const;
  // d beta / d delta and d^2 beta / d delta^2 of beta = atan(lR tan(delta) / L).
  std::array<double, 2> SlipDerivatives(double delta) const;
  // Bounds of v and |delta| at node k (ramps from the measured state).
  double SpeedUpper(int k) const;
  double SpeedLower(int k) const;
  double SteerBound(int k) const;

  NmpcParams params_;
  int n_;
  double dt_;
  State x0_{};
  double yaw_rate_offset_ = 0.0;
  double lateral_velocity_ = 0.0;
  double inv_capacity_ = 0.0;
  Pose2 X_WR_;
  double v_ref_ = 0.0;

  std::vector<Increment> increments_;
  bool increments_valid_ = false;

  NmpcIterate start_;
  NmpcIterate solution_;
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  bool deadline_hit_ = false;
  double step_tolerance_ = 0.0;
  bool settled_ = false;
  int iterations_ = 0;
  bool has_solution_ = false;
  bool fail_evaluations_ = false;
};

}  // namespace teleopsim::control
