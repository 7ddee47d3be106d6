// The on-board NMPC (docs/design.md section 7): the TNLP's derivatives, the prediction model, warm
// start, bounds, the fallback chain and the realtime deadline.
#include "control/nmpc.h"

#include <gtest/gtest.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "control/grip_limit.h"
#include "control/kinematic_model.h"
#include "control/messages.h"
#include "control/nmpc_problem.h"
#include "physics/units.h"
#include "tests/control/nmpc_loop.h"
#include "tests/control/reference_path.h"

#ifdef TELEOPSIM_MUMPS_5_5
#include <dmumps_c.h>
#endif

namespace teleopsim::control {
namespace {

using namespace testing_nmpc;

#ifdef TELEOPSIM_MUMPS_5_5
constexpr MUMPS_INT kMumpsUseCommWorld = -987654;  // MUMPS' sequential "communicator"
#endif

// --- The TNLP -------------------------------------------------------------------------------

struct Sparse {
  std::vector<Ipopt::Index> rows;
  std::vector<Ipopt::Index> cols;
  std::vector<double> values;
};

class ProblemFixture : public ::testing::Test {
 protected:
  ProblemFixture() : problem_(NmpcParams{}) {
    Ipopt::TNLP::IndexStyleEnum style;
    problem_.get_nlp_info(n_, m_, nnz_jac_, nnz_h_, style);
    EXPECT_EQ(style, Ipopt::TNLP::C_STYLE);
  }

  // A random point around a plausible plan, with random data and multipliers.
  void Randomise(unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    // even seeds: a grip limit the random plans' lateral accelerations (up to ~10 m/s^2) reach
    problem_.SetData({{3.0 * u(rng), 2.0 * u(rng), u(rng)},
                      6.0 + u(rng),
                      0.3 * u(rng),
                      0.2 * u(rng),
                      0.5 * u(rng),
                      seed % 2 == 0 ? 3.0 + u(rng) : std::numeric_limits<double>::infinity()},
                     {{8.0 + 2.0 * u(rng), 3.0 * u(rng), 2.0 * u(rng)}, 6.0});
    w_.assign(static_cast<std::size_t>(n_), 0.0);
    for (int k = 0; k <= problem_.intervals(); ++k) {
      double* x = w_.data() + NmpcProblem::StateIndex(k);
      x[NmpcProblem::kX] = 0.15 * k + 0.3 * u(rng);
      x[NmpcProblem::kY] = 0.05 * k + 0.3 * u(rng);
      x[NmpcProblem::kYaw] = 0.02 * k + 0.5 * u(rng);
      x[NmpcProblem::kV] = 6.0 + 2.0 * u(rng);
      x[NmpcProblem::kDelta] = 0.5 * u(rng);
      if (k < problem_.intervals()) {
        x[NmpcProblem::kSteerRate] = 0.4 * u(rng);
        x[NmpcProblem::kAccel] = 3.0 * u(rng);
      }
    }
    lambda_.resize(static_cast<std::size_t>(m_));
    for (double& l : lambda_) {
      l = 10.0 * u(rng);
    }
    obj_factor_ = 0.5 + 0.5 * u(rng);
  }

  double F(const std::vector<double>& w) {
    double f = 0.0;
    EXPECT_TRUE(problem_.eval_f(n_, w.data(), true, f));
    return f;
  }
  std::vector<double> Gradient(const std::vector<double>& w) {
    std::vector<double> g(static_cast<std::size_t>(n_));
    EXPECT_TRUE(problem_.eval_grad_f(n_, w.data(), true, g.data()));
    return g;
  }
  std::vector<double> G(const std::vector<double>& w) {
    std::vector<double> g(static_cast<std::size_t>(m_));
    EXPECT_TRUE(problem_.eval_g(n_, w.data(), true, m_, g.data()));
    return g;
  }
  Sparse Jacobian(const std::vector<double>& w) {
    Sparse j{std::vector<Ipopt::Index>(static_cast<std::size_t>(nnz_jac_)),
             std::vector<Ipopt::Index>(static_cast<std::size_t>(nnz_jac_)),
             std::vector<double>(static_cast<std::size_t>(nnz_jac_))};
    EXPECT_TRUE(problem_.eval_jac_g(n_, w.data(), true, m_, nnz_jac_, j.rows.data(), j.cols.data(),
                                    nullptr));
    EXPECT_TRUE(
        problem_.eval_jac_g(n_, w.data(), true, m_, nnz_jac_, nullptr, nullptr, j.values.data()));
    return j;
  }
  Sparse Hessian(const std::vector<double>& w) {
    const auto nnz = static_cast<std::size_t>(nnz_h_);
    Sparse h{std::vector<Ipopt::Index>(nnz), std::vector<Ipopt::Index>(nnz),
             std::vector<double>(nnz)};
    EXPECT_TRUE(problem_.eval_h(n_, w.data(), true, obj_factor_, m_, lambda_.data(), true, nnz_h_,
                                h.rows.data(), h.cols.data(), nullptr));
    EXPECT_TRUE(problem_.eval_h(n_, w.data(), true, obj_factor_, m_, lambda_.data(), true, nnz_h_,
                                nullptr, nullptr, h.values.data()));
    return h;
  }
  // Row-major dense copy; `symmetric` mirrors a lower triangle.
  std::vector<double> Dense(const Sparse& a, Ipopt::Index rows, bool symmetric) const {
    const auto n = static_cast<std::size_t>(n_);
    std::vector<double> d(static_cast<std::size_t>(rows) * n, 0.0);
    for (std::size_t e = 0; e < a.values.size(); ++e) {
      const auto r = static_cast<std::size_t>(a.rows[e]);
      const auto c = static_cast<std::size_t>(a.cols[e]);
      d[r * n + c] = a.values[e];
      if (symmetric) {
        d[c * n + r] = a.values[e];
      }
    }
    return d;
  }
  // Gradient of the Lagrangian obj_factor f + lambda^T g from the TNLP's own first derivatives.
  std::vector<double> LagrangianGradient(const std::vector<double>& w) {
    std::vector<double> g = Gradient(w);
    for (double& v : g) {
      v *= obj_factor_;
    }
    const Sparse j = Jacobian(w);
    for (std::size_t e = 0; e < j.values.size(); ++e) {
      g[static_cast<std::size_t>(j.cols[e])] +=
          lambda_[static_cast<std::size_t>(j.rows[e])] * j.values[e];
    }
    return g;
  }
  double Step(double x) const { return kFiniteDifferenceStep * std::max(1.0, std::abs(x)); }

  NmpcProblem problem_;
  Ipopt::Index n_ = 0;
  Ipopt::Index m_ = 0;
  Ipopt::Index nnz_jac_ = 0;
  Ipopt::Index nnz_h_ = 0;
  std::vector<double> w_;
  std::vector<double> lambda_;
  double obj_factor_ = 1.0;
};

TEST_F(ProblemFixture, SizesAndSparsityStructure) {
  EXPECT_EQ(n_, 355);
  EXPECT_EQ(m_, 255);
  Randomise(1);
  const Sparse j = Jacobian(w_);
  std::set<std::pair<int, int>> seen;
  for (std::size_t e = 0; e < j.rows.size(); ++e) {
    ASSERT_TRUE(j.rows[e] >= 0 && j.rows[e] < m_ && j.cols[e] >= 0 && j.cols[e] < n_) << e;
    EXPECT_TRUE(seen.insert({j.rows[e], j.cols[e]}).second) << "duplicate Jacobian entry";
  }
  const Sparse h = Hessian(w_);
  seen.clear();
  for (std::size_t e = 0; e < h.rows.size(); ++e) {
    ASSERT_TRUE(h.rows[e] < n_ && h.cols[e] >= 0) << e;
    EXPECT_GE(h.rows[e], h.cols[e]) << "Hessian entries must be in the lower triangle";
    EXPECT_TRUE(seen.insert({h.rows[e], h.cols[e]}).second) << "duplicate Hessian entry";
  }
}

TEST_F(ProblemFixture, DerivativesMatchCentralDifferences) {
  for (unsigned seed = 1; seed <= 4; ++seed) {
    SCOPED_TRACE(seed);
    Randomise(seed);
    const auto n = static_cast<std::size_t>(n_);
    const std::vector<double> grad = Gradient(w_);
    const std::vector<double> jac = Dense(Jacobian(w_), m_, false);
    const std::vector<double> hess = Dense(Hessian(w_), n_, true);
    int bad = 0;
    const auto check = [&](const char* what, std::size_t r, std::size_t i, double exact,
                           double fd) {
      if (std::abs(fd - exact) > kDerivativeRelTol * std::max(1.0, std::abs(fd)) && ++bad <= 10) {
        ADD_FAILURE() << what << "[" << r << "][" << i << "] " << exact << " vs " << fd;
      }
    };
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<double> plus = w_;
      std::vector<double> minus = w_;
      plus[i] += Step(w_[i]);
      minus[i] -= Step(w_[i]);
      const double span = plus[i] - minus[i];
      check("grad_f", 0, i, grad[i], (F(plus) - F(minus)) / span);
      const std::vector<double> g_plus = G(plus);
      const std::vector<double> g_minus = G(minus);
      for (std::size_t r = 0; r < g_plus.size(); ++r) {
        check("jac_g", r, i, jac[r * n + i], (g_plus[r] - g_minus[r]) / span);
      }
      const std::vector<double> l_plus = LagrangianGradient(plus);
      const std::vector<double> l_minus = LagrangianGradient(minus);
      for (std::size_t r = 0; r < n; ++r) {
        check("hess", r, i, hess[r * n + i], (l_plus[r] - l_minus[r]) / span);
      }
    }
    EXPECT_EQ(bad, 0);
  }
}

TEST(NmpcModel, MatchesTheKinematicModel) {
  // Steering at the actuator's rate limit and saturated acceleration for the whole horizon:
  // both models then integrate the same ODE.
  const NmpcParams params;
  NmpcProblem problem(params);
  const KinematicState start{{1.0, -2.0, 0.3}, 5.0, -0.2};
  problem.SetData({start.X_WV, start.speed, start.road_wheel}, {{}, 10.0});
  NmpcProblem::State x{start.X_WV.x, start.X_WV.y, start.X_WV.yaw, start.speed, start.road_wheel};
  for (int k = 0; k < problem.intervals(); ++k) {
    x = problem.Step(x, {params.max_steer_rate_radps, params.max_accel_mps2});
  }
  KinematicModelParams kinematic;
  ASSERT_NEAR(RoadWheelRateLimit(kinematic), params.max_steer_rate_radps, 1e-15);
  KinematicState state = start;
  for (int i = 0; i < 1000; ++i) {
    StepKinematic(kinematic, kinematic.max_road_wheel_rad, 1e3, 1e-3, &state);
  }
  EXPECT_NEAR(x[NmpcProblem::kX], state.X_WV.x, kModelPositionTol);
  EXPECT_NEAR(x[NmpcProblem::kY], state.X_WV.y, kModelPositionTol);
  EXPECT_NEAR(x[NmpcProblem::kYaw], state.X_WV.yaw, kModelYawTol);
  EXPECT_NEAR(x[NmpcProblem::kV], state.speed, kModelLinearTol);
  EXPECT_NEAR(x[NmpcProblem::kDelta], state.road_wheel, kModelLinearTol);
}

TEST(NmpcModel, DisturbancesEnterAsYawRateAndBodyLateralVelocity) {
  // Independent check of the disturbance terms: Euler at 0.1 ms on the written-out ODE.
  const NmpcParams params;
  NmpcProblem problem(params);
  const double d_r = 0.05;
  const double d_vy = 0.3;
  problem.SetData({{0.0, 0.0, 0.4}, 6.0, 0.1, d_r, d_vy}, {{}, 10.0});
  NmpcProblem::State x{0.0, 0.0, 0.4, 6.0, 0.1};
  const NmpcProblem::Input u{0.2, -1.0};
  for (int k = 0; k < problem.intervals(); ++k) {
    x = problem.Step(x, u);
  }
  double X = 0.0, Y = 0.0, yaw = 0.4, v = 6.0, delta = 0.1;
  const double h = 1e-4;
  for (int i = 0; i < 10000; ++i) {
    const double beta = std::atan(params.cg_to_rear_m / params.wheelbase_m * std::tan(delta));
    X += h * (v * std::cos(yaw + beta) - d_vy * std::sin(yaw));
    Y += h * (v * std::sin(yaw + beta) + d_vy * std::cos(yaw));
    yaw += h * (v * std::cos(beta) * std::tan(delta) / params.wheelbase_m + d_r);
    v += h * u[1];
    delta += h * u[0];
  }
  // Euler's global error at 0.1 ms over 1 s: ~1e-4 m.
  EXPECT_NEAR(x[NmpcProblem::kX], X, 1e-3);
  EXPECT_NEAR(x[NmpcProblem::kY], Y, 1e-3);
  EXPECT_NEAR(x[NmpcProblem::kYaw], yaw, 1e-3);
}

TEST(NmpcModel, TheGripLimitCapsTheTurnAndSlowerTurnsTighter) {
  // Constant inputs: the yaw rate is constant, so the interval's yaw change is exact.
  const NmpcParams params;
  NmpcProblem problem(params);
  const double delta = 0.5;
  const double tan_beta = params.cg_to_rear_m / params.wheelbase_m * std::tan(delta);
  const double curvature =
      std::tan(delta) / params.wheelbase_m / std::sqrt(1.0 + tan_beta * tan_beta);
  const double capacity = 3.0;
  double previous = 0.0;
  for (double v : {9.0, 7.0, 5.0}) {
    problem.SetData({{0.0, 0.0, 0.0}, v, delta, 0.0, 0.0, capacity}, {{}, 10.0});
    const NmpcProblem::State x = problem.Step({0.0, 0.0, 0.0, v, delta}, {0.0, 0.0});
    const double path_curvature = x[NmpcProblem::kYaw] / problem.dt() / v;
    EXPECT_NEAR(path_curvature, curvature * GripFactor(v * v * curvature / capacity), 1e-12) << v;
    EXPECT_LT(v * v * path_curvature, capacity) << v;  // never past the capacity
    EXPECT_GT(path_curvature, previous) << v;          // less speed, a tighter turn
    previous = path_curvature;
  }
  // braking at the capacity leaves half of it to turn
  problem.SetData({{0.0, 0.0, 0.0}, 9.0, delta, 0.0, 0.0, capacity}, {{}, 10.0});
  const double coasting = problem.Step({0.0, 0.0, 0.0, 9.0, delta}, {0.0, 0.0})[NmpcProblem::kYaw];
  const double braking =
      problem.Step({0.0, 0.0, 0.0, 9.0, delta}, {0.0, -capacity})[NmpcProblem::kYaw];
  EXPECT_LT(braking, 0.6 * coasting);
}

TEST(NmpcModel, GripShareIsTheGripFactorsLargestArgument) {
  // Constant steering: braking, the first interval asks the most; driving, the last (its start,
  // at v + a (N - 1) h); each with its capacity shared as in the model's friction circle.
  const NmpcParams params;
  NmpcProblem problem(params);
  const double v = 8.0, delta = 0.2, capacity = 6.0;
  const double tan_beta = params.cg_to_rear_m / params.wheelbase_m * std::tan(delta);
  const double curvature =
      std::tan(delta) / params.wheelbase_m / std::sqrt(1.0 + tan_beta * tan_beta);
  const auto expected = [&](double speed, double accel) {
    return speed * speed * curvature / capacity * (1.0 + (accel / capacity) * (accel / capacity));
  };
  problem.SetData({{0.0, 0.0, 0.0}, v, delta, 0.0, 0.0, capacity}, {{}, 10.0});
  NmpcIterate& plan = problem.start();
  problem.Rollout({0.0, -3.0}, &plan);
  EXPECT_NEAR(problem.GripShare(plan), expected(v, -3.0), 1e-12);
  problem.Rollout({0.0, 2.0}, &plan);
  const double last_speed = v + 2.0 * (problem.intervals() - 1) * problem.dt();
  EXPECT_NEAR(problem.GripShare(plan), expected(last_speed, 2.0), 1e-12);
  problem.SetData({{0.0, 0.0, 0.0}, v, delta, 0.0, 0.0, std::numeric_limits<double>::infinity()},
                  {{}, 10.0});
  EXPECT_EQ(problem.GripShare(plan), 0.0);  // the plain kinematic model has no limit
}

// --- The controller ------------------------------------------------------------------------

TEST(Nmpc, WarmStartNeedsFewerIterationsThanTheColdStart) {
  NmpcParams params;
  params.max_iterations = 50;  // converge every solve, so the counts compare
  params.step_tol = 0.0;
  Nmpc nmpc(params);
  const Circle circle;
  const LoopResult r = RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 25);
  const int cold = r.outputs.front().iterations;
  EXPECT_EQ(r.outputs.front().status, NmpcStatus::kConverged);
  for (std::size_t i = 1; i < r.outputs.size(); ++i) {
    EXPECT_EQ(r.outputs[i].status, NmpcStatus::kConverged);
    EXPECT_LT(r.outputs[i].iterations, cold) << "solve " << i;
  }
}

TEST(Nmpc, UnreachableReferenceGivesBoundedCommands) {
  const NmpcParams params;
  Nmpc nmpc(params);
  KinematicState state{{0.0, 0.0, 0.0}, kSpeed, 0.0};
  const KinematicModelParams plant;
  for (int step = 0; step < 100; ++step) {
    // 30 m to the side of the car, always.
    const Pose2 ref{state.X_WV.x - 30.0 * std::sin(state.X_WV.yaw),
                    state.X_WV.y + 30.0 * std::cos(state.X_WV.yaw), state.X_WV.yaw};
    NmpcOutput out;
    ASSERT_NO_THROW(out = nmpc.Solve({state.X_WV, state.speed, state.road_wheel}, {ref, kSpeed}));
    EXPECT_NE(out.status, NmpcStatus::kFailed) << "step " << step;
    EXPECT_LE(std::abs(out.road_wheel_cmd), params.max_road_wheel_rad + kBoundTol);
    EXPECT_LE(std::abs(out.road_wheel_cmd - state.road_wheel),
              params.max_steer_rate_radps * kDt + kBoundTol);
    EXPECT_GE(out.accel_cmd, -params.max_decel_mps2 - kBoundTol);
    EXPECT_LE(out.accel_cmd, params.max_accel_mps2 + kBoundTol);
    ASSERT_EQ(out.path.size(), 51u);
    for (const Pose2& p : out.path) {
      ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.yaw));
    }
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
    }
  }
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(Nmpc, SpeedAboveALoweredLimitStaysFeasible) {
  // The operator drops V_ref from 26 to 15 km/h: the plan must brake, never fail.
  const NmpcParams params;
  Nmpc nmpc(params);
  const Circle circle;
  const double low = 15.0 / units::kKmhPerMps;
  const LoopResult r = RunLoop(
      &nmpc, circle.path, circle.Start(), [&](double t) { return t < 0.5 ? kSpeed : low; }, 150);
  for (std::size_t i = 0; i < r.outputs.size(); ++i) {
    EXPECT_NE(r.outputs[i].status, NmpcStatus::kFailed) << "solve " << i;
  }
  EXPECT_LT(r.outputs[26].accel_cmd, -1.0);  // braking at once
  // The ramp max(V_ref, v_0 - max_decel t / 2) reaches 15 km/h within 1 s.
  EXPECT_LE(r.states.back().speed, low + kBoundTol);
}

TEST(Nmpc, AZeroLimitKeepsTheProblemStructure) {
  // V_ref 0 at a standstill makes the speed bounds of every node coincide at 0; those speeds
  // must stay variables (Ipopt reuses the first solve's structure), so the car sets off when
  // the limit rises, and stops again when it drops back to 0.
  const NmpcParams params;
  Nmpc nmpc(params);
  const Circle circle;
  KinematicState start = circle.Start();
  start.speed = 0.0;
  const LoopResult go = RunLoop(
      &nmpc, circle.path, start, [](double t) { return t < 0.5 ? 0.0 : kSpeed; }, 250);
  EXPECT_GE(go.states.back().speed, 0.9 * kSpeed);
  const LoopResult stop = RunLoop(
      &nmpc, circle.path, go.states.back(), [](double) { return 0.0; }, 150);
  EXPECT_LE(stop.states.back().speed, kStandstillTol);
  EXPECT_EQ(nmpc.stats().failed, 0);
}

TEST(Nmpc, ForcedFailuresWalkTheFallbackChain) {
  NmpcParams params;
  ASSERT_EQ(params.max_consecutive_failures, 3);
  Nmpc nmpc(params);
  const Circle circle;
  KinematicState state = circle.Start();
  const KinematicModelParams plant;
  std::size_t hint = 0;
  const auto solve = [&] {
    hint = circle.path.Closest(state.X_WV, hint);
    const NmpcOutput out = nmpc.Solve({state.X_WV, state.speed, state.road_wheel},
                                      {circle.path.Reference(hint, kSpeed), kSpeed});
    EXPECT_LE(std::abs(out.road_wheel_cmd - state.road_wheel),
              params.max_steer_rate_radps * kDt + kBoundTol);
    const double target = state.speed + out.accel_cmd / plant.speed_gain;
    for (int i = 0; i < 20; ++i) {
      StepKinematic(plant, out.road_wheel_cmd, target, kDt / 20.0, &state);
    }
    return out;
  };
  for (int i = 0; i < 10; ++i) {
    EXPECT_EQ(solve().fallback, NmpcFallback::kNone);
  }
  const Pose2 plan_node2 = solve().path[2];
  nmpc.ForceFailures(3);
  const NmpcOutput first = solve();
  EXPECT_EQ(first.status, NmpcStatus::kFailed);
  EXPECT_EQ(first.fallback, NmpcFallback::kShiftedPlan);
  // The previous plan shifted by one interval: its node 2 is now node 1.
  EXPECT_EQ(first.path[1].x, plan_node2.x);
  EXPECT_EQ(first.path[1].y, plan_node2.y);
  EXPECT_EQ(solve().fallback, NmpcFallback::kShiftedPlan);
  const NmpcOutput tracker = solve();
  EXPECT_EQ(tracker.fallback, NmpcFallback::kSafeTracker);
  EXPECT_GT(tracker.road_wheel_cmd, 0.0);  // toward the reference, inside the left turn
  EXPECT_LT(tracker.accel_cmd, 0.0);       // slowing toward the safe speed
  const NmpcOutput recovered = solve();
  EXPECT_NE(recovered.status, NmpcStatus::kFailed);
  EXPECT_EQ(recovered.fallback, NmpcFallback::kColdStart);
  EXPECT_EQ(solve().fallback, NmpcFallback::kNone);

  const NmpcStats& s = nmpc.stats();
  EXPECT_EQ(s.solves, 16);
  EXPECT_EQ(s.failed, 3);
  EXPECT_EQ(s.converged + s.capped, 13);
  EXPECT_EQ(s.shifted_plan, 2);
  EXPECT_EQ(s.safe_tracker, 1);
  EXPECT_EQ(s.cold_starts, 1);

  // Without a plan (first solve, or after Reset) a failure goes straight to the safe tracker.
  nmpc.Reset();
  nmpc.ForceFailures(1);
  EXPECT_EQ(solve().fallback, NmpcFallback::kSafeTracker);
  EXPECT_EQ(solve().fallback, NmpcFallback::kColdStart);
  EXPECT_EQ(nmpc.stats().safe_tracker, 2);
  EXPECT_EQ(nmpc.stats().cold_starts, 2);
}

TEST(Nmpc, RealtimeDeadlineCapsTheSolve) {
  NmpcParams params;
  params.realtime_deadline_ms = 1e-9;  // passed before Ipopt's first callback
  Nmpc nmpc(params);
  const Circle circle;
  const KinematicState start = circle.Start();
  const NmpcOutput out = nmpc.Solve({start.X_WV, start.speed, start.road_wheel},
                                    {circle.path.Reference(0, kSpeed), kSpeed});
  EXPECT_EQ(out.status, NmpcStatus::kCapped);
  EXPECT_EQ(out.iterations, 0);
  EXPECT_EQ(out.fallback, NmpcFallback::kNone);
}

TEST(Nmpc, StepToleranceEndsAWarmSolveOnceItsStepIsSmall) {
  // The same circle with a generous iteration cap, once run to Ipopt's tolerance and once with
  // a step tolerance: the latter stops earlier, as capped, after at least one iteration.
  NmpcParams params;
  params.max_iterations = 20;
  params.step_tol = 0.0;
  Nmpc converging(params);
  params.step_tol = 0.2;
  Nmpc settling(params);
  const Circle circle;
  const LoopResult full = RunLoop(&converging, circle.path, circle.Start(), kConstantSpeed, 25);
  const LoopResult cut = RunLoop(&settling, circle.path, circle.Start(), kConstantSpeed, 25);
  int full_iterations = 0, cut_iterations = 0;
  for (std::size_t i = 1; i < cut.outputs.size(); ++i) {
    EXPECT_EQ(full.outputs[i].status, NmpcStatus::kConverged) << i;
    EXPECT_EQ(cut.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_GE(cut.outputs[i].iterations, 1) << i;
    full_iterations += full.outputs[i].iterations;
    cut_iterations += cut.outputs[i].iterations;
  }
  EXPECT_LT(cut_iterations, full_iterations);
  EXPECT_EQ(cut.outputs.front().status, NmpcStatus::kConverged);  // a cold solve converges
  EXPECT_LT(cut.max_cte, 0.1);
}

TEST(Nmpc, NearTheFrictionLimitAWarmSolveUsesItsOwnStepTolerance) {
  // The circle's steady turn asks 5.2 m/s^2: 65 % of a capacity of 8 (near the limit at 60 %),
  // 26 % of 20. There, near_limit_step_tol 0 runs the warm solves to Ipopt's tolerance while
  // 0.2 (step_tol's) stops them early; far from the limit the two controllers are identical.
  const Circle circle;
  const auto loop = [&](double capacity, double near_limit_step_tol) {
    NmpcParams params;
    params.max_iterations = 50;
    params.near_limit_step_tol = near_limit_step_tol;
    Nmpc nmpc(params);
    const auto with_capacity = [capacity](NmpcMeasurement& m, const NmpcReference&) {
      m.lateral_capacity = capacity;
    };
    return RunLoop(&nmpc, circle.path, circle.Start(), kConstantSpeed, 10, nullptr, with_capacity);
  };
  const LoopResult near_tight = loop(8.0, 0.0);
  const LoopResult near_loose = loop(8.0, 0.2);
  const LoopResult far_tight = loop(20.0, 0.0);
  const LoopResult far_loose = loop(20.0, 0.2);
  int tight_iterations = 0, loose_iterations = 0;
  for (std::size_t i = 1; i < near_tight.outputs.size(); ++i) {
    EXPECT_EQ(near_tight.outputs[i].status, NmpcStatus::kConverged) << i;
    EXPECT_EQ(near_loose.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_EQ(far_tight.outputs[i].status, NmpcStatus::kCapped) << i;
    EXPECT_EQ(far_tight.outputs[i].iterations, far_loose.outputs[i].iterations) << i;
    EXPECT_EQ(far_tight.outputs[i].road_wheel_cmd, far_loose.outputs[i].road_wheel_cmd) << i;
    tight_iterations += near_tight.outputs[i].iterations;
    loose_iterations += near_loose.outputs[i].iterations;
  }
  EXPECT_GT(tight_iterations, loose_iterations);
}

TEST(Nmpc, IpoptCpuTimeReadsZero) {
  // control/nmpc.cpp replaces Ipopt::CpuTime and Ipopt::SysTime (getrusage per timed task): the
  // CPU time of a solve, which libipopt sums from its own calls, is then exactly 0.
  NmpcParams params;
  params.max_iterations = 3;
  const Ipopt::SmartPtr<NmpcProblem> problem = new NmpcProblem(params);
  problem->SetData({{0.0, 0.0, 0.0}, kSpeed, 0.0}, {{kSpeed, 1.0, 0.0}, kSpeed});
  problem->Rollout({0.0, 0.0}, &problem->start());
  const Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  ASSERT_TRUE(app->Options()->SetIntegerValue("print_level", 0));
  ASSERT_TRUE(app->Options()->SetStringValue("sb", "yes"));
  ASSERT_TRUE(app->Options()->SetIntegerValue("max_iter", params.max_iterations));
  ASSERT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  app->OptimizeTNLP(problem);
  ASSERT_EQ(app->Statistics()->IterationCount(), params.max_iterations);
  EXPECT_EQ(app->Statistics()->TotalCpuTime(), 0.0);
  EXPECT_GT(app->Statistics()->TotalWallclockTime(), 0.0);
}

TEST(Nmpc, OptionsThatNeedIpoptsCpuTimeAreRefused) {
  // With CpuTime replaced these would never act; the message names the way out.
  for (const char* name :
       {"max_cpu_time", "print_timing_statistics", "timing_statistics", "Max_CPU_Time"}) {
    EXPECT_THROW(CheckIpoptOption(name), std::invalid_argument) << name;
  }
  try {
    CheckIpoptOption("max_cpu_time");
    ADD_FAILURE() << "max_cpu_time accepted";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("max_cpu_time"), std::string::npos) << message;
    EXPECT_NE(message.find("section 12"), std::string::npos) << message;
    EXPECT_NE(message.find("nmpc.realtime_deadline_ms"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(CheckIpoptOption("tol"));
  EXPECT_NO_THROW(CheckIpoptOption("max_iter"));
}

#ifdef TELEOPSIM_MUMPS_5_5
TEST(Nmpc, MumpsSaveSizeEstimateReadsZero) {
  // control/nmpc.cpp replaces MUMPS 5.5's save-file sizing: after an analysis through MUMPS' C
  // interface (a 2 x 2 symmetric system) the size it reports, RINFO(7) in MB, is exactly 0 (the
  // library's own routine gives 0.011 MB here).
  DMUMPS_STRUC_C id{};
  id.job = -1;  // initialise
  id.par = 1;
  id.sym = 2;
  id.comm_fortran = kMumpsUseCommWorld;
  dmumps_c(&id);
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;  // no output streams
  id.icntl[3] = 0;
  MUMPS_INT rows[] = {1, 2, 2};
  MUMPS_INT cols[] = {1, 1, 2};
  double values[] = {4.0, 1.0, 3.0};
  id.n = 2;
  id.nnz = 3;
  id.irn = rows;
  id.jcn = cols;
  id.a = values;
  id.job = 1;  // analysis
  dmumps_c(&id);
  EXPECT_EQ(id.infog[0], 0);
  EXPECT_EQ(id.rinfo[6], 0.0);
  id.job = -2;  // release
  dmumps_c(&id);
}
#endif

}  // namespace
}  // namespace teleopsim::control
