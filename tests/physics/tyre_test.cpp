// The tyre model against the reference figures of docs/design.md section 4.8: Magic Formula
// pure slip, friction ellipse, relaxation and low-speed behaviour.
#include "physics/tyre.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "physics/units.h"

namespace teleopsim::physics {
namespace {

// The reference figures are quoted to 2-3 significant digits ("~0.15", "~72.3 kN/rad"); 2 %
// covers the coarsest of them and would still catch a wrong coefficient or a missing LFZO.
constexpr double kReferenceTol = 0.02;
// Peaks are located by golden-section search to ~1e-10 in slip, where the curve is flat to
// ~1e-15 relative; 1e-9 leaves room for rounding in the Magic Formula itself.
constexpr double kPeakTol = 1e-9;
// Central difference with step 1e-6 around zero slip: truncation ~(B h)^2 ~ 1e-10, rounding
// ~1e-16 D / (K h) ~ 1e-10; 1e-6 is far above both and far below any mu dependence.
constexpr double kStiffnessTol = 1e-6;
// Allowed excess over mu Fz, for rounding only.
constexpr double kFrictionTol = 1e-9;
// Results that differ only by rounding of the same arithmetic, in their own units.
constexpr double kRoundingTol = 1e-12;
// Our closed-form ellipse against the reference's acos/tan form: both round at ~1e-16 relative, but
// tan(beta) amplifies that near beta = pi/2; relative to Fz.
constexpr double kEllipseFormTol = 1e-9;
// Combined force with the other slip at 1e-12 against the pure force: the change is ~K 1e-12,
// far below 1e-6 N.
constexpr double kContinuityTol = 1e-6;  // N
// The relaxation lengths are checked against values quoted to three decimals.
constexpr double kLengthTol = 1e-3;  // m
// After one relaxation length the implicit step reaches 1 - (1 + e)^(-1/e), e = |Vx| dt / sigma,
// instead of 1 - 1/e: 0.5 % lower at e = 0.033 (10 m/s); 1 % allows for that.
constexpr double kRelaxationTol = 0.01;
// Tread spring K / sigma against the force: at 1 mm (3-7 % of the deflection where the linear
// spring reaches mu Fz) the Magic Formula's curvature softens it by 0.2-0.3 %; at the 20 % slope
// (19 % of mu Fz) by 1-2 %.
constexpr double kSmallDeflectionTol = 0.01;
constexpr double kSlopeDeflectionTol = 0.05;
// Corner-mass oscillation: with the damping the velocity amplitude in the third second is below
// 1e-6 of the first second's (zeta ~0.4 at 18-28 rad/s); without it it keeps 18-100 %.
constexpr double kSettledFraction = 1e-3;
constexpr double kSustainedFraction = 0.05;
constexpr double kStillSpeed = 1e-6;  // m/s, "at rest" after the transients have decayed
// Roll-back after a locked-wheel stop: the released tread spring (zeta 0.5) overshoots its
// static deflection sigma mu Fz / K by ~18 %; without the low-speed bound it is ~15 times.
constexpr double kRollbackFactor = 1.5;

constexpr double kDt = 1e-3;           // s, the simulator's step
constexpr double kLoadFront = 4275.0;  // N, static front wheel load
constexpr double kLoadRear = 3970.0;   // N, static rear wheel load
using units::kGravity;
using units::kRadPerDeg;

struct Peak {
  double slip = 0.0;
  double force = 0.0;
};

// Maximum of f over [0, hi]: a coarse scan, then golden-section search around the best sample.
Peak FindPeak(const std::function<double(double)>& f, double hi) {
  constexpr int kSamples = 2000;
  int best = 0;
  for (int i = 1; i <= kSamples; ++i) {
    if (f(hi * i / kSamples) > f(hi * best / kSamples)) {
      best = i;
    }
  }
  double a = hi * std::max(best - 1, 0) / kSamples;
  double b = hi * std::min(best + 1, kSamples) / kSamples;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  while (b - a > 1e-12) {
    const double c = b - ratio * (b - a);
    const double d = a + ratio * (b - a);
    if (f(c) > f(d)) {
      b = d;
    } else {
      a = c;
    }
  }
  return {0.5 * (a + b), f(0.5 * (a + b))};
}

Peak LongitudinalPeak(const TyreParams& p, double fz, double mu) {
  return FindPeak([&](double k) { return PureLongitudinalForce(p, fz, mu, k); }, 1.0);
}

Peak LateralPeak(const TyreParams& p, double fz, double mu) {
  return FindPeak([&](double a) { return -PureLateralForce(p, fz, mu, a); },
                  0.5 * std::numbers::pi);
}

// The friction ellipse exactly as docs/design.md section 4.8 writes it, valid away from its
// singularities.
TyreForce NotesEllipse(const TyreParams& p, double fz, double mu, double kappa, double alpha) {
  const double fx0 = PureLongitudinalForce(p, fz, mu, kappa);
  const double fy0 = PureLateralForce(p, fz, mu, alpha);
  const double beta = std::acos(std::abs(kappa) / std::hypot(kappa, std::sin(alpha)));
  const double mu_x_act = std::abs(fx0) / fz;
  const double mu_y_act = std::abs(fy0) / fz;
  const double mu_x_max = mu;  // Dx / Fz
  const double mu_y_max = mu;
  const double mu_x_c = 1.0 / std::hypot(1.0 / mu_x_act, std::tan(beta) / mu_y_max);
  const double mu_y_c = std::tan(beta) / std::hypot(1.0 / mu_x_max, std::tan(beta) / mu_y_act);
  return {fx0 * mu_x_c / mu_x_act, fy0 * mu_y_c / mu_y_act};
}

double Magnitude(const TyreForce& f) {
  return std::hypot(f.fx, f.fy);
}

TEST(TyrePureSlip, ReferenceFiguresAt4275N) {
  const TyreParams p;
  EXPECT_NEAR(CorneringStiffness(p, kLoadFront), 72.3e3, kReferenceTol * 72.3e3);
  EXPECT_NEAR(LongitudinalSlipStiffness(p, kLoadFront), 97.3e3, kReferenceTol * 97.3e3);

  // the reference peaks are those of the unscaled tyre, i.e. on a road of its native friction
  const double mu_x = NativeLongitudinalPeakFriction(p, kLoadFront);
  const double mu_y = NativeLateralPeakFriction(p, kLoadFront);
  EXPECT_NEAR(mu_x, 1.16, kReferenceTol * 1.16);
  EXPECT_NEAR(mu_y, 1.03, kReferenceTol * 1.03);
  const Peak px = LongitudinalPeak(p, kLoadFront, mu_x);
  const Peak py = LateralPeak(p, kLoadFront, mu_y);
  EXPECT_NEAR(px.force, mu_x * kLoadFront, kPeakTol * kLoadFront);
  EXPECT_NEAR(py.force, mu_y * kLoadFront, kPeakTol * kLoadFront);
  EXPECT_NEAR(px.slip, 0.15, kReferenceTol * 0.15);
  EXPECT_NEAR(py.slip, 10.9 * kRadPerDeg, kReferenceTol * 10.9 * kRadPerDeg);
}

TEST(TyrePureSlip, SignConvention) {
  const TyreParams p;
  EXPECT_GT(PureLongitudinalForce(p, kLoadFront, 1.0, 0.05), 0.0);  // driving
  EXPECT_LT(PureLongitudinalForce(p, kLoadFront, 1.0, -0.05), 0.0);
  // opposes leftward sliding
  EXPECT_LT(PureLateralForce(p, kLoadFront, 1.0, 2.0 * kRadPerDeg), 0.0);
  EXPECT_EQ(PureLongitudinalForce(p, kLoadFront, 1.0, 0.0), 0.0);
  EXPECT_EQ(PureLateralForce(p, kLoadFront, 1.0, 0.0), 0.0);
}

TEST(TyrePureSlip, PeakEqualsRoadMuTimesLoadWithStiffnessUnchanged) {
  const TyreParams p;
  const double h = 1e-6;
  for (const double fz : {kLoadRear, kLoadFront}) {
    const double kx = LongitudinalSlipStiffness(p, fz);
    const double ky = CorneringStiffness(p, fz);
    for (const double mu : {1.0, 0.7, 0.5, 0.33}) {
      EXPECT_NEAR(LongitudinalPeak(p, fz, mu).force, mu * fz, kPeakTol * fz) << fz << " " << mu;
      EXPECT_NEAR(LateralPeak(p, fz, mu).force, mu * fz, kPeakTol * fz) << fz << " " << mu;
      const double slope_x =
          (PureLongitudinalForce(p, fz, mu, h) - PureLongitudinalForce(p, fz, mu, -h)) / (2.0 * h);
      const double slope_y =
          -(PureLateralForce(p, fz, mu, h) - PureLateralForce(p, fz, mu, -h)) / (2.0 * h);
      EXPECT_NEAR(slope_x, kx, kStiffnessTol * kx) << fz << " " << mu;
      EXPECT_NEAR(slope_y, ky, kStiffnessTol * ky) << fz << " " << mu;
    }
  }
}

TEST(TyrePureSlip, LowerMuPeaksAtSmallerSlip) {
  // B = K / (C D) rises as D falls with K fixed, so the peak moves in
  const TyreParams p;
  EXPECT_LT(LongitudinalPeak(p, kLoadFront, 0.5).slip, LongitudinalPeak(p, kLoadFront, 1.0).slip);
  EXPECT_LT(LateralPeak(p, kLoadFront, 0.5).slip, LateralPeak(p, kLoadFront, 1.0).slip);
}

TEST(TyrePureSlip, OddSymmetry) {
  const TyreParams p;
  for (const double s : {1e-9, 0.01, 0.1, 0.15, 0.5, 1.0, 3.0}) {
    EXPECT_EQ(PureLongitudinalForce(p, kLoadFront, 0.8, -s),
              -PureLongitudinalForce(p, kLoadFront, 0.8, s));
    EXPECT_EQ(PureLateralForce(p, kLoadFront, 0.8, -s), -PureLateralForce(p, kLoadFront, 0.8, s));
    const TyreForce f = CombinedForce(p, kLoadFront, 0.8, s, 0.5 * s);
    const TyreForce g = CombinedForce(p, kLoadFront, 0.8, -s, -0.5 * s);
    EXPECT_EQ(g.fx, -f.fx);
    EXPECT_EQ(g.fy, -f.fy);
  }
}

TEST(TyrePureSlip, RelaxationLengthAtTheStaticLoads) {
  const TyreParams p;
  EXPECT_NEAR(LateralRelaxationLength(p, kLoadRear), 0.483, kLengthTol);
  EXPECT_NEAR(LateralRelaxationLength(p, kLoadFront), 0.504, kLengthTol);
}

TEST(TyreCombinedSlip, RecoversPureSlip) {
  const TyreParams p;
  for (const double s : {0.02, 0.15, 0.6}) {
    const TyreForce fk = CombinedForce(p, kLoadFront, 1.0, s, 0.0);
    EXPECT_EQ(fk.fx, PureLongitudinalForce(p, kLoadFront, 1.0, s));
    EXPECT_EQ(fk.fy, 0.0);
    const TyreForce fa = CombinedForce(p, kLoadFront, 1.0, 0.0, s);
    EXPECT_EQ(fa.fx, 0.0);
    EXPECT_EQ(fa.fy, PureLateralForce(p, kLoadFront, 1.0, s));
    // and continuously as the other slip vanishes
    const TyreForce fk_eps = CombinedForce(p, kLoadFront, 1.0, s, 1e-12);
    const TyreForce fa_eps = CombinedForce(p, kLoadFront, 1.0, 1e-12, s);
    EXPECT_NEAR(fk_eps.fx, fk.fx, kContinuityTol);
    EXPECT_NEAR(fk_eps.fy, 0.0, kContinuityTol);
    EXPECT_NEAR(fa_eps.fx, 0.0, kContinuityTol);
    EXPECT_NEAR(fa_eps.fy, fa.fy, kContinuityTol);
  }
  const TyreForce zero = CombinedForce(p, kLoadFront, 1.0, 0.0, 0.0);
  EXPECT_EQ(zero.fx, 0.0);
  EXPECT_EQ(zero.fy, 0.0);
}

TEST(TyreCombinedSlip, MatchesTheNotesFormula) {
  const TyreParams p;
  for (const double mu : {1.0, 0.5}) {
    for (const double kappa : {-0.8, -0.1, 0.03, 0.15, 0.4}) {
      for (const double alpha : {-0.5, -0.05, 0.01, 0.2}) {
        const TyreForce ours = CombinedForce(p, kLoadFront, mu, kappa, alpha);
        const TyreForce notes = NotesEllipse(p, kLoadFront, mu, kappa, alpha);
        EXPECT_NEAR(ours.fx, notes.fx, kEllipseFormTol * kLoadFront) << kappa << " " << alpha;
        EXPECT_NEAR(ours.fy, notes.fy, kEllipseFormTol * kLoadFront) << kappa << " " << alpha;
      }
    }
  }
}

TEST(TyreCombinedSlip, NeverOutsideTheFrictionEllipse) {
  const TyreParams p;
  for (const double mu : {1.0, 0.33}) {
    for (int i = -40; i <= 40; ++i) {
      for (int j = -40; j <= 40; ++j) {
        const double kappa = 0.025 * i;
        const double alpha = 0.5 * std::numbers::pi * j / 40.0;
        const TyreForce f = CombinedForce(p, kLoadFront, mu, kappa, alpha);
        ASSERT_LE(Magnitude(f), mu * kLoadFront * (1.0 + kFrictionTol)) << kappa << " " << alpha;
      }
    }
  }
}

TEST(TyreCombinedSlip, LateralForceFallsAsLongitudinalSlipRises) {
  const TyreParams p;
  const double alpha = 4.0 * kRadPerDeg;
  double previous = std::abs(CombinedForce(p, kLoadFront, 1.0, 0.0, alpha).fy);
  for (int i = 1; i <= 100; ++i) {
    const double fy = std::abs(CombinedForce(p, kLoadFront, 1.0, 0.01 * i, alpha).fy);
    ASSERT_LT(fy, previous) << i;
    previous = fy;
  }
  EXPECT_LT(std::abs(CombinedForce(p, kLoadFront, 1.0, 0.15, alpha).fy),
            0.7 * std::abs(PureLateralForce(p, kLoadFront, 1.0, alpha)));
}

TEST(TyreRobustness, NoNanOrInfAnywhere) {
  const TyreParams p;
  const std::vector<double> values = {0.0, 1e-12, -1e-12, 1.0, -1.0, 1e3, -1e3};
  const std::vector<double> loads = {0.0, 1e-12, -1e-12, -100.0, kLoadFront, 1e5};
  for (const double fz : loads) {
    for (const double mu : {0.0, 1e-12, 1.0}) {
      for (const double s : values) {
        for (const double s2 : values) {
          ASSERT_TRUE(std::isfinite(PureLongitudinalForce(p, fz, mu, s)));
          ASSERT_TRUE(std::isfinite(PureLateralForce(p, fz, mu, s)));
          const TyreForce f = CombinedForce(p, fz, mu, s, s2);
          ASSERT_TRUE(std::isfinite(f.fx) && std::isfinite(f.fy)) << fz << " " << s << " " << s2;
        }
        for (const double vy : values) {
          for (const double omega_r : values) {
            TyreSlipState state;
            const TyreInput in{fz, mu, s, vy, omega_r};
            for (int step = 0; step < 3; ++step) {
              const TyreOutput out = StepTyre(p, in, kDt, &state);
              ASSERT_TRUE(std::isfinite(out.fx) && std::isfinite(out.fy) &&
                          std::isfinite(out.slip_ratio) && std::isfinite(out.slip_angle) &&
                          std::isfinite(state.u) && std::isfinite(state.v))
                  << fz << " " << mu << " " << s << " " << vy << " " << omega_r;
              ASSERT_LE(std::hypot(out.fx, out.fy), std::max(mu * fz, 0.0) * (1.0 + kFrictionTol));
            }
          }
        }
      }
    }
  }
}

TEST(TyreRobustness, InTheAirNoForceAndTheDeflectionsDecay) {
  const TyreParams p;
  TyreSlipState state{0.02, -0.03};
  for (int i = 0; i < 100; ++i) {
    const TyreOutput out = StepTyre(p, {0.0, 1.0, 20.0, 1.0, 25.0}, kDt, &state);
    ASSERT_EQ(out.fx, 0.0);
    ASSERT_EQ(out.fy, 0.0);
  }
  // 0.1 s is ten carcass time constants
  EXPECT_LT(std::abs(state.u), 1e-3 * 0.02);
  EXPECT_LT(std::abs(state.v), 1e-3 * 0.03);
  EXPECT_GT(std::abs(state.u), 0.0);  // decays rather than resets
}

TEST(TyreRelaxation, SteadyStateMatchesTheCombinedSlipForces) {
  const TyreParams p;
  const double vx = 20.0;
  const TyreInput in{kLoadFront, 0.8, vx, vx * std::tan(3.0 * kRadPerDeg), vx * 1.05};
  TyreSlipState state;
  TyreOutput out;
  for (int i = 0; i < 2000; ++i) {  // 40 m, ~80 relaxation lengths
    out = StepTyre(p, in, kDt, &state);
  }
  EXPECT_NEAR(out.slip_ratio, 0.05, kRoundingTol);
  EXPECT_NEAR(out.slip_angle, 3.0 * kRadPerDeg, kRoundingTol);
  const TyreForce f = CombinedForce(p, kLoadFront, 0.8, 0.05, 3.0 * kRadPerDeg);
  EXPECT_NEAR(out.fx, f.fx, kRoundingTol * kLoadFront);
  EXPECT_NEAR(out.fy, f.fy, kRoundingTol * kLoadFront);
  EXPECT_GT(out.fx, 0.0);
  EXPECT_LT(out.fy, 0.0);
}

TEST(TyreRelaxation, ReachesSixtyThreePercentAfterOneRelaxationLength) {
  const TyreParams p;
  const double sigma_a = LateralRelaxationLength(p, kLoadFront);
  for (const double vx : {5.0, 10.0}) {
    const double kappa_ss = 0.01;
    const double tan_alpha_ss = 0.01;
    const TyreInput in{kLoadFront, 1.0, vx, vx * tan_alpha_ss, vx * (1.0 + kappa_ss)};
    TyreSlipState state;
    TyreOutput out;
    double distance = 0.0;
    bool longitudinal_checked = false;
    while (distance < sigma_a - 0.5 * vx * kDt) {
      out = StepTyre(p, in, kDt, &state);
      distance += vx * kDt;
      if (!longitudinal_checked && distance > p.sigma_k_m - 0.5 * vx * kDt) {
        EXPECT_NEAR(out.slip_ratio / kappa_ss, 1.0 - std::exp(-1.0), kRelaxationTol) << vx;
        longitudinal_checked = true;
      }
    }
    EXPECT_NEAR(std::tan(out.slip_angle) / tan_alpha_ss, 1.0 - std::exp(-1.0), kRelaxationTol)
        << vx;
  }
}

// Applies contact velocities at Vx = 0 for `seconds`, then holds still for one step.
TyreOutput DisplaceAtStandstill(const TyreParams& p, double fz, double omega_r, double vy,
                                double seconds, TyreSlipState* state) {
  const int steps = static_cast<int>(std::lround(seconds / kDt));
  for (int i = 0; i < steps; ++i) {
    StepTyre(p, {fz, 1.0, 0.0, vy, omega_r}, kDt, state);
  }
  return StepTyre(p, {fz, 1.0, 0.0, 0.0, 0.0}, kDt, state);
}

TEST(TyreStandstill, SmallDisplacementIsATreadSpring) {
  const TyreParams p;
  TyreSlipState state;
  const TyreOutput out = DisplaceAtStandstill(p, kLoadFront, 0.01, 0.01, 0.1, &state);
  EXPECT_NEAR(state.u, 1e-3, kRoundingTol);
  EXPECT_NEAR(state.v, 1e-3, kRoundingTol);
  const double kx = LongitudinalSlipStiffness(p, kLoadFront) / p.sigma_k_m;
  const double ky = CorneringStiffness(p, kLoadFront) / LateralRelaxationLength(p, kLoadFront);
  EXPECT_NEAR(out.fx, kx * 1e-3, kSmallDeflectionTol * kx * 1e-3);
  EXPECT_NEAR(out.fy, -ky * 1e-3, kSmallDeflectionTol * ky * 1e-3);
}

TEST(TyreStandstill, LargeDisplacementIsBoundedByFriction) {
  const TyreParams p;
  for (const double sign : {1.0, -1.0}) {
    TyreSlipState state;
    const TyreOutput out =
        DisplaceAtStandstill(p, kLoadFront, 0.1 * sign, -0.1 * sign, 1.0, &state);
    EXPECT_LE(std::hypot(out.fx, out.fy), kLoadFront * (1.0 + kFrictionTol));
    EXPECT_GT(std::hypot(out.fx, out.fy), 0.5 * kLoadFront);
    // the tread holds no more deflection than where its linear spring reaches mu Fz
    EXPECT_LE(
        std::abs(state.u),
        p.sigma_k_m * kLoadFront / LongitudinalSlipStiffness(p, kLoadFront) * (1.0 + kFrictionTol));
    EXPECT_LE(std::abs(state.v), LateralRelaxationLength(p, kLoadFront) * kLoadFront /
                                     CorneringStiffness(p, kLoadFront) * (1.0 + kFrictionTol));
  }
}

// A corner mass on one tread spring, explicit Euler at 1 kHz, StepTyre for the force.
struct CornerRun {
  double initial_peak = 0.0;  // largest |velocity perturbation| in the first second, m/s
  double late_peak = 0.0;     // largest |velocity perturbation| in the third second, m/s
  double drift_m = 0.0;       // displacement at the end, m
};

CornerRun RunCorner(const TyreParams& p, bool lateral, double vx, double v0, double f_ext) {
  const double m = p.corner_mass_kg;
  double velocity = v0;  // perturbation of the mass velocity in the tested direction
  double x = 0.0;
  TyreSlipState state;
  CornerRun run;
  for (int i = 0; i < 3000; ++i) {
    const TyreInput in = lateral ? TyreInput{kLoadFront, 1.0, vx, velocity, vx}
                                 : TyreInput{kLoadFront, 1.0, vx + velocity, 0.0, vx};
    const TyreOutput out = StepTyre(p, in, kDt, &state);
    velocity += ((lateral ? out.fy : out.fx) + f_ext) / m * kDt;
    x += velocity * kDt;
    if (i < 1000) {
      run.initial_peak = std::max(run.initial_peak, std::abs(velocity));
    } else if (i >= 2000) {
      run.late_peak = std::max(run.late_peak, std::abs(velocity));
    }
  }
  run.drift_m = x;
  return run;
}

TEST(TyreStandstill, LowSpeedDampingSettlesTheTreadSpring) {
  const TyreParams p;
  TyreParams undamped = p;
  undamped.low_speed_damping_ratio = 0.0;
  for (const bool lateral : {true, false}) {
    for (const double vx : {0.0, 0.5}) {
      const CornerRun damped = RunCorner(p, lateral, vx, 0.05, 0.0);
      EXPECT_LT(damped.late_peak, kSettledFraction * damped.initial_peak) << lateral << " " << vx;
      const CornerRun free = RunCorner(undamped, lateral, vx, 0.05, 0.0);
      EXPECT_GT(free.late_peak, kSustainedFraction * free.initial_peak) << lateral << " " << vx;
    }
  }
}

TEST(TyreStandstill, HoldsOnASlope) {
  const TyreParams p;
  const double slope_force = p.corner_mass_kg * kGravity * std::sin(std::atan(0.2));  // 20 %
  for (const bool lateral : {true, false}) {
    const CornerRun run = RunCorner(p, lateral, 0.0, 0.0, slope_force);
    const double stiffness =
        lateral ? CorneringStiffness(p, kLoadFront) / LateralRelaxationLength(p, kLoadFront)
                : LongitudinalSlipStiffness(p, kLoadFront) / p.sigma_k_m;
    EXPECT_LT(run.late_peak, kStillSpeed) << lateral;
    EXPECT_NEAR(run.drift_m, slope_force / stiffness, kSlopeDeflectionTol * slope_force / stiffness)
        << lateral;
  }
}

TEST(TyreStandstill, LockedWheelStopsWithoutRollingBack) {
  // Without the low-speed deflection bound the slip of the skid (kappa = -1, u = -sigma_k) would
  // survive the stop and push the car ~0.2 m back.
  const TyreParams p;
  const double m = p.corner_mass_kg;
  const double spring_deflection =
      p.sigma_k_m * kLoadFront / LongitudinalSlipStiffness(p, kLoadFront);
  for (const double v0 : {1.0, 5.0, 20.0}) {
    TyreSlipState state;
    double vx = v0;
    double x = 0.0;
    double x_stop = -1.0;
    double x_min = 1e9;
    for (int i = 0; i < 8000; ++i) {
      const TyreOutput out = StepTyre(p, {kLoadFront, 1.0, vx, 0.0, 0.0}, kDt, &state);
      vx += out.fx / m * kDt;
      x += vx * kDt;
      if (x_stop < 0.0 && vx <= 0.0) {
        x_stop = x;
      }
      if (x_stop >= 0.0) {
        x_min = std::min(x_min, x);
      }
    }
    ASSERT_GE(x_stop, 0.0) << v0;
    EXPECT_LT(x_stop - x_min, kRollbackFactor * spring_deflection) << v0;
    EXPECT_LT(std::abs(vx), kStillSpeed) << v0;
  }
}

}  // namespace
}  // namespace teleopsim::physics
