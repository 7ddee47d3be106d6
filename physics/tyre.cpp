#include "physics/tyre.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::physics {
namespace {

// Numerical floor for the relaxation lengths: sigma_alpha -> 0 with the load, and the slips are
// deflection / sigma. Tread stiffness K / sigma stays finite because K vanishes with the load too.
constexpr double kMinRelaxationLength = 1e-3;  // m

// Magic Formula coefficients of one direction; d is the peak force, N.
struct Curve {
  double b = 0.0;
  double c = 0.0;
  double d = 0.0;
  double e = 0.0;
};

struct Coefficients {
  Curve x;
  Curve y;
  double kx = 0.0;  // N
  double ky = 0.0;  // |Ky|, N/rad
};

double NominalLoad(const TyreParams& p) {
  return p.fnomin_n * p.lfzo;
}

double LoadIncrement(const TyreParams& p, double fz) {
  const double fz0 = NominalLoad(p);
  return (fz - fz0) / fz0;
}

// sin(2 atan(q)) without trigonometry.
double SinTwiceAtan(double q) {
  return 2.0 * q / (1.0 + q * q);
}

double SlipStiffnessX(const TyreParams& p, double fz, double dfz) {
  return fz * (p.pkx1 + p.pkx2 * dfz) * std::exp(p.pkx3 * dfz);
}

double SlipStiffnessY(const TyreParams& p, double fz) {
  const double fz0 = NominalLoad(p);
  return std::abs(p.pky1) * fz0 * SinTwiceAtan(fz / (p.pky2 * fz0));
}

// Requires fz > 0. The peak factor is set to mu * Fz directly: that is the native D times
// lmu = mu * Fz / D_native, and stays meaningful at loads where D_native would turn negative.
Coefficients MakeCoefficients(const TyreParams& p, double fz, double mu) {
  const double dfz = LoadIncrement(p, fz);
  const double peak = mu * fz;
  Coefficients k;
  k.kx = SlipStiffnessX(p, fz, dfz);
  k.ky = SlipStiffnessY(p, fz);
  k.x.c = p.pcx1;
  k.x.d = peak;
  k.x.e = std::min(p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz, 1.0);
  k.y.c = p.pcy1;
  k.y.d = peak;
  k.y.e = std::min(p.pey1 + p.pey2 * dfz, 1.0);
  if (peak > 0.0) {
    // B = K / (C D) keeps the slope at zero slip at K whatever the road mu
    k.x.b = k.kx / (k.x.c * peak);
    k.y.b = k.ky / (k.y.c * peak);
  }
  return k;
}

// D sin(C atan(B s - E (B s - atan(B s)))), odd in s; zero when d == 0 (b is then 0 as well).
double MagicFormula(const Curve& m, double s) {
  const double bs = m.b * s;
  return m.d * std::sin(m.c * std::atan(bs - m.e * (bs - std::atan(bs))));
}

// The friction ellipse of docs/design.md section 4.8, beta = acos(|kappa| / hypot(kappa,
// sin alpha)), with tan(beta) = |sin alpha| / |kappa| substituted and the common factors
// cancelled:
//   Fx = Fx0 mu_x,c / mu_x,act = Fx0 Dy |kappa| / hypot(Dy |kappa|, |Fx0| |sin alpha|)
//   Fy = Fy0 mu_y,c / mu_y,act = Fy0 Dx |sin alpha| / hypot(Dx |sin alpha|, |Fy0| |kappa|)
// This form has no division by mu_act, kappa or cos(beta). Where a denominator vanishes the
// corresponding pure force is zero too, so keeping it is the continuous limit.
TyreForce Combine(const Coefficients& k, double kappa, double sin_alpha, double fx0, double fy0) {
  const double nx = k.y.d * std::abs(kappa);
  const double mx = std::abs(fx0 * sin_alpha);
  const double ny = k.x.d * std::abs(sin_alpha);
  const double my = std::abs(fy0 * kappa);
  const double den_x = std::sqrt(nx * nx + mx * mx);
  const double den_y = std::sqrt(ny * ny + my * my);
  TyreForce f;
  f.fx = den_x > 0.0 ? fx0 * (nx / den_x) : fx0;
  f.fy = den_y > 0.0 ? fy0 * (ny / den_y) : fy0;
  return f;
}

// Slip where the linear part K s of the curve reaches the peak D, -.
double LinearSaturationSlip(const Curve& m, double stiffness) {
  return stiffness > 0.0 ? m.d / stiffness : 0.0;
}

}  // namespace

double PureLongitudinalForce(const TyreParams& params, double fz, double mu_road, double kappa) {
  if (fz <= 0.0) {
    return 0.0;
  }
  return MagicFormula(MakeCoefficients(params, fz, std::max(mu_road, 0.0)).x, kappa);
}

double PureLateralForce(const TyreParams& params, double fz, double mu_road, double alpha) {
  if (fz <= 0.0) {
    return 0.0;
  }
  return -MagicFormula(MakeCoefficients(params, fz, std::max(mu_road, 0.0)).y, alpha);
}

TyreForce CombinedForce(const TyreParams& params, double fz, double mu_road, double kappa,
                        double alpha) {
  if (fz <= 0.0) {
    return {};
  }
  const Coefficients k = MakeCoefficients(params, fz, std::max(mu_road, 0.0));
  return Combine(k, kappa, std::sin(alpha), MagicFormula(k.x, kappa), -MagicFormula(k.y, alpha));
}

double CorneringStiffness(const TyreParams& params, double fz) {
  return fz > 0.0 ? SlipStiffnessY(params, fz) : 0.0;
}

double LongitudinalSlipStiffness(const TyreParams& params, double fz) {
  return fz > 0.0 ? SlipStiffnessX(params, fz, LoadIncrement(params, fz)) : 0.0;
}

double NativeLongitudinalPeakFriction(const TyreParams& params, double fz) {
  return params.pdx1 + params.pdx2 * LoadIncrement(params, fz);
}

double NativeLateralPeakFriction(const TyreParams& params, double fz) {
  return params.pdy1 + params.pdy2 * LoadIncrement(params, fz);
}

// PAC2002 (MF-Tyre 5.2) form without camber: sigma_alpha = PTY1 sin(2 atan(Fz / (PTY2 Fz0')))
// R0 LFZO. It gives 0.483 m at 3970 N and 0.504 m at 4275 N, the ~0.48-0.50 m of
// docs/design.md section 4.8; without the LFZO factor it would be 0.60-0.62 m.
double LateralRelaxationLength(const TyreParams& params, double fz) {
  const double fz0 = NominalLoad(params);
  const double sigma = params.pty1 * SinTwiceAtan(std::max(fz, 0.0) / (params.pty2 * fz0)) *
                       params.r0_m * params.lfzo;
  return std::max(sigma, kMinRelaxationLength);
}

TyreOutput StepTyre(const TyreParams& params, const TyreInput& input, double dt,
                    TyreSlipState* state) {
  const double mu = std::max(input.mu_road, 0.0);
  TyreOutput out;
  out.mu_x_peak = mu;
  out.mu_y_peak = mu;
  if (input.fz <= 0.0) {
    // no contact patch: no force and no slip; the carcass springs back
    const double tau = params.airborne_relaxation_s;
    const double decay = tau > 0.0 ? tau / (tau + dt) : 0.0;
    state->u *= decay;
    state->v *= decay;
    return out;
  }

  const double sigma_k = std::max(params.sigma_k_m, kMinRelaxationLength);
  const double sigma_a = LateralRelaxationLength(params, input.fz);
  const double speed = std::abs(input.vx);
  const double slip_vx = input.omega_r - input.vx;  // contact slip velocity, driving positive
  const Coefficients k = MakeCoefficients(params, input.fz, mu);

  // implicit in the decay term, so stable for any |Vx| dt / sigma and exact at steady state
  state->u = (state->u + slip_vx * dt) / (1.0 + speed * dt / sigma_k);
  state->v = (state->v + input.vy * dt) / (1.0 + speed * dt / sigma_a);

  const bool low_speed = params.v_low_mps > 0.0 && speed < params.v_low_mps;
  if (low_speed) {
    // As |Vx| -> 0 the deflection stops decaying and would keep the slip of a slide that has
    // ended (a car braked to a stop on locked wheels would be pushed back ~0.2 m). A tread at rest
    // holds no more than where its linear spring K / sigma reaches mu Fz, so the bound tends to
    // sigma D / K at standstill and opens up with the slip velocity, clear of the steady-state
    // deflection sigma |Vs| / |Vx| by v_low.
    const double u_max =
        sigma_k * (LinearSaturationSlip(k.x, k.kx) + std::abs(slip_vx) / params.v_low_mps);
    const double v_max =
        sigma_a * (LinearSaturationSlip(k.y, k.ky) + std::abs(input.vy) / params.v_low_mps);
    state->u = std::clamp(state->u, -u_max, u_max);
    state->v = std::clamp(state->v, -v_max, v_max);
  }

  const double kappa = state->u / sigma_k;
  const double tan_alpha = state->v / sigma_a;
  const double alpha = std::atan(tan_alpha);
  const double sin_alpha = tan_alpha / std::sqrt(1.0 + tan_alpha * tan_alpha);
  out.slip_ratio = kappa;
  out.slip_angle = alpha;
  TyreForce f = Combine(k, kappa, sin_alpha, MagicFormula(k.x, kappa), -MagicFormula(k.y, alpha));

  if (low_speed) {
    // The relaxation alone leaves the tread springs nearly undamped here (decay rate
    // |Vx| / sigma -> 0): damp the slip velocity, fading out linearly with speed.
    const double zeta = params.low_speed_damping_ratio * (1.0 - speed / params.v_low_mps);
    const double m = params.corner_mass_kg;
    const double c_x = 2.0 * zeta * std::sqrt(std::max(k.kx / sigma_k * m, 0.0));
    const double c_y = 2.0 * zeta * std::sqrt(std::max(k.ky / sigma_a * m, 0.0));
    f.fx += c_x * slip_vx;
    f.fy -= c_y * input.vy;
  }

  // The ellipse keeps the slip forces inside mu Fz (Dx = Dy = mu Fz, so a circle); the damping
  // may not, and sliding friction is the bound on the total.
  const double f_max = mu * input.fz;
  const double f_sq = f.fx * f.fx + f.fy * f.fy;
  if (f_sq > f_max * f_max) {
    const double scale = f_max / std::sqrt(f_sq);
    f.fx *= scale;
    f.fy *= scale;
  }
  out.fx = f.fx;
  out.fy = f.fy;
  return out;
}

}  // namespace teleopsim::physics
