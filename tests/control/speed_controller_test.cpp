// The speed controller against its own closed-form behaviour on a pure-integrator plant
// (v' = a - d): the output bounds, zero steady-state error only with the integral term, and the
// overshoot after a long saturation, which the integral clamp bounds.
#include "control/speed_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace teleopsim::control {
namespace {

constexpr double kDt = 0.001;  // s, the plant step the closed loop runs the controller at
// Forward Euler at 1 ms against the exact solution of the same linear ODE: the error is
// O(kDt * r) relative, r ~ 1 / s the fastest root, i.e. ~0.1 %; 1 % leaves margin and is far
// below what a wrong gain or a missing clamp changes (tens of %, or x40).
constexpr double kEulerRelTol = 0.01;

// The loop e' = -(kp e + I), I' = ki e with no clamp active: the roots of s^2 + kp s + ki
// (both real and negative for the defaults: kp^2 > 4 ki).
struct Roots {
  double slow, fast;  // 1/s, both < 0, slow closer to 0
};
Roots LoopRoots(const SpeedControllerParams& p) {
  const double disc = std::sqrt(p.kp * p.kp - 4.0 * p.ki);
  return {(-p.kp + disc) / 2.0, (-p.kp - disc) / 2.0};
}

// Largest |e| after the error crosses zero with the integral at I0 (e(0) = 0, e'(0) = -I0):
// e(t) = -I0 (e^{r1 t} - e^{r2 t}) / (r1 - r2), extreme at t* = ln(r2 / r1) / (r1 - r2).
double OvershootFromZeroCrossing(const SpeedControllerParams& p, double integral) {
  const Roots r = LoopRoots(p);
  const double t_peak = std::log(r.fast / r.slow) / (r.slow - r.fast);
  return std::abs(integral) * (std::exp(r.slow * t_peak) - std::exp(r.fast * t_peak)) /
         (r.slow - r.fast);
}

TEST(SpeedController, RequestsStayWithinTheBounds) {
  const SpeedControllerParams p;
  SpeedController c(p);
  EXPECT_EQ(c.Step(20.0, 0.0, kDt), p.max_accel_mps2) << "far below V_ref: full acceleration";
  c.Reset();
  EXPECT_EQ(c.Step(0.0, 20.0, kDt), -p.max_decel_mps2) << "far above V_ref: full braking";
  c.Reset();
  // within the bounds: kp e plus one step of the integral
  EXPECT_NEAR(c.Step(1.0, 0.5, kDt), p.kp * 0.5 + p.ki * 0.5 * kDt, 1e-15);
}

// The plant v' = a - d (a constant drag or grade d) from V_ref for `seconds`; the final error.
double SteadyError(const SpeedControllerParams& p, double v_ref, double drag, double seconds) {
  SpeedController c(p);
  double v = v_ref;
  for (long i = 0; i < std::lround(seconds / kDt); ++i)
    v += (c.Step(v_ref, v, kDt) - drag) * kDt;
  return v_ref - v;
}

TEST(SpeedController, OnlyTheIntegralTermRemovesASteadyError) {
  const SpeedControllerParams p;
  constexpr double kVRef = 10.0, kDrag = 0.5;  // m/s, m/s^2 (within the integral's limit 2)
  ASSERT_LT(kDrag, p.integral_limit);
  // 60 s are 20 time constants of the slow root (1 / 0.35 s): the PI error has decayed from
  // ~d / kp to < 1e-8 m/s; 1e-6 leaves rounding margin
  const double settle = 20.0 / std::abs(LoopRoots(p).slow);
  EXPECT_NEAR(SteadyError(p, kVRef, kDrag, settle), 0.0, 1e-6);
  // P alone stops where kp e = d: the error the integral is there to remove (d / kp = 0.33 m/s)
  SpeedControllerParams p_only = p;
  p_only.ki = 0.0;
  EXPECT_NEAR(SteadyError(p_only, kVRef, kDrag, settle), kDrag / p.kp, 1e-6);
}

// The car held (blocked) with the error e_hold for `hold_s`, then released onto v' = a: the
// largest overshoot past V_ref.
double OvershootAfterHold(const SpeedControllerParams& p, double v_ref, double v_hold,
                          double hold_s) {
  SpeedController c(p);
  for (long i = 0; i < std::lround(hold_s / kDt); ++i)
    c.Step(v_ref, v_hold, kDt);
  double v = v_hold, overshoot = 0.0;
  const double sign = v_ref > v_hold ? 1.0 : -1.0;
  for (long i = 0; i < std::lround(30.0 / kDt); ++i) {
    v += c.Step(v_ref, v, kDt) * kDt;
    overshoot = std::max(overshoot, sign * (v - v_ref));
  }
  return overshoot;
}

TEST(SpeedController, AfterALongSaturationTheOvershootIsTheClampedIntegrals) {
  // 20 s held 10 m/s short of V_ref would wind an unclamped integral to ki e t = 80 m/s^2. With
  // the clamp it ends at integral_limit; released, the request stays saturated, then kp e +
  // I_max until e = 0 (I cannot grow past the clamp), then the linear loop from e = 0, I = I_max:
  // the overshoot is OvershootFromZeroCrossing(I_max) = 1.03 m/s for the defaults. The same
  // braking from 10 m/s above V_ref, against the lower clamp.
  const SpeedControllerParams p;
  const double expected = OvershootFromZeroCrossing(p, p.integral_limit);
  EXPECT_NEAR(OvershootAfterHold(p, 10.0, 0.0, 20.0), expected, kEulerRelTol * expected)
      << "accelerating";
  EXPECT_NEAR(OvershootAfterHold(p, 5.0, 15.0, 20.0), expected, kEulerRelTol * expected)
      << "braking";
}

}  // namespace
}  // namespace teleopsim::control
