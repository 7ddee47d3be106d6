// The NMPC's optimisation problem (docs/design.md section 7): the TNLP's sizes and derivatives,
// and its prediction model against the kinematic model, the disturbances and the grip limit.
#include "control/nmpc_problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "control/grip_limit.h"
#include "control/kinematic_model.h"
#include "control/nmpc.h"
#include "tests/control/nmpc_loop.h"

namespace teleopsim::control {
namespace {

using namespace testing_nmpc;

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

}  // namespace
}  // namespace teleopsim::control
