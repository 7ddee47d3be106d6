#pragma once

namespace teleopsim::physics {

// Tyre model (docs/design.md sections 4.2 and 4.8): Magic Formula pure slip in the PAC2002 /
// MF 5.2 form, friction-ellipse combined slip, first-order relaxation of both slips and extra
// damping at low speed.
//
// Sign convention (ours, not ISO), in the wheel frame at the contact point (x forward, y left):
// slip ratio kappa = (R_e omega - Vx) / |Vx|, positive when driving, and Fx = +MF_x(kappa);
// slip angle alpha with tan(alpha) = Vy / |Vx|, and Fy = -MF_y(alpha) opposes the lateral sliding.
//
// Road mu is the peak tyre-road friction: each direction's peak factor is scaled so that the peak
// force is exactly mu_road * Fz, with the slip stiffnesses Kx, Ky unchanged.

// Coefficients default to a public sedan tyre set, 245/40 R18 (PAC2002, no combined-slip terms).
struct TyreParams {
  double fnomin_n = 4850.0;  // FNOMIN, nominal load, N
  double lfzo = 0.81;        // LFZO, nominal-load scale, - (Fz0' = FNOMIN * LFZO = 3928.5 N)
  double r0_m = 0.344;       // R0, unloaded radius, m

  // Vertical contact, used by the vehicle's wheel model.
  double vertical_stiffness_npm = 280.8e3;  // N/m (280.8e3 typ)
  double vertical_damping_nspm = 500.0;     // N s/m (500 typ)

  // Longitudinal pure slip.
  double pcx1 = 1.6411;    // shape factor Cx, - (1.6411)
  double pdx1 = 1.1739;    // peak friction at Fz0', - (1.1739)
  double pdx2 = -0.16395;  // peak friction change with load, - (-0.16395)
  double pex1 = 0.46403;   // curvature Ex at Fz0', - (0.46403)
  double pex2 = 0.25022;   // curvature change with load, - (0.25022)
  double pex3 = 0.067842;  // curvature change with load squared, - (0.067842)
  double pkx1 = 22.303;    // slip stiffness Kx / Fz at Fz0', - (22.303)
  double pkx2 = 0.48896;   // slip stiffness change with load, - (0.48896)
  double pkx3 = 0.21253;   // exponent of the slip stiffness change with load, - (0.21253)

  // Lateral pure slip.
  double pcy1 = 1.3507;      // shape factor Cy, - (1.3507)
  double pdy1 = 1.0489;      // peak friction at Fz0', - (1.0489)
  double pdy2 = -0.18033;    // peak friction change with load, - (-0.18033)
  double pey1 = -0.0074722;  // curvature Ey at Fz0', - (-0.0074722)
  double pey2 = -0.0063208;  // curvature change with load, - (-0.0063208)
  double pky1 = -21.92;      // max cornering stiffness / Fz0', 1/rad (-21.92; ISO sign)
  double pky2 = 2.0012;      // load at max cornering stiffness / Fz0', - (2.0012)

  // Relaxation.
  double pty1 = 2.1439;     // peak lateral relaxation length / R0, - (2.1439)
  double pty2 = 1.9829;     // load at the peak relaxation length / Fz0', - (1.9829)
  double sigma_k_m = 0.30;  // longitudinal relaxation length, m (0.3 typ)

  // Low-speed damping, opposing the contact slip velocity, fading out linearly up to v_low_mps.
  double v_low_mps = 2.0;                // speed where the damping has faded out, m/s (1-3 typ)
  double low_speed_damping_ratio = 0.5;  // at standstill, of the critical damping of the tread
                                         // spring K / sigma against corner_mass_kg, - (0.5)
  double corner_mass_kg = 420.0;         // vehicle mass carried by this wheel, kg (420 typ; the
                                         // vehicle sets it from each wheel's static load)

  // Once the wheel leaves the ground the carcass springs back with this time constant.
  double airborne_relaxation_s = 0.01;  // s (0.01 typ)
};

// Relaxation deflections, the state integrated by StepTyre.
struct TyreSlipState {
  double u = 0.0;  // longitudinal deflection, m (relaxed slip ratio = u / sigma_k)
  double v = 0.0;  // lateral deflection, m (tan of the relaxed slip angle = v / sigma_alpha)
};

// Contact-point conditions of one wheel, in the wheel frame.
struct TyreInput {
  double fz = 0.0;       // vertical load, N (<= 0: wheel in the air)
  double mu_road = 1.0;  // peak tyre-road friction at the contact point, -
  double vx = 0.0;       // longitudinal contact-point velocity, m/s
  double vy = 0.0;       // lateral contact-point velocity, left positive, m/s
  double omega_r = 0.0;  // wheel spin times effective rolling radius R_e, m/s
};

struct TyreOutput {
  double fx = 0.0;          // longitudinal force on the wheel, N
  double fy = 0.0;          // lateral force on the wheel, left positive, N
  double slip_ratio = 0.0;  // relaxed slip ratio u / sigma_k, -
  double slip_angle = 0.0;  // relaxed slip angle atan(v / sigma_alpha), rad
  double mu_x_peak = 0.0;   // peak longitudinal friction used, -
  double mu_y_peak = 0.0;   // peak lateral friction used, -
};

struct TyreForce {
  double fx = 0.0;  // N
  double fy = 0.0;  // N, left positive
};

// Pure longitudinal slip force Fx0 at slip ratio `kappa`, N.
double PureLongitudinalForce(const TyreParams& params, double fz, double mu_road, double kappa);
// Pure lateral slip force Fy0 at slip angle `alpha` (rad), with our sign: negative for alpha > 0.
double PureLateralForce(const TyreParams& params, double fz, double mu_road, double alpha);
// Steady-state combined-slip forces (friction ellipse) at slip ratio `kappa` and slip angle
// `alpha` (rad).
TyreForce CombinedForce(const TyreParams& params, double fz, double mu_road, double kappa,
                        double alpha);

// |Ky|, N/rad; independent of mu_road.
double CorneringStiffness(const TyreParams& params, double fz);
// Kx = dFx0/dkappa at kappa = 0, N; independent of mu_road.
double LongitudinalSlipStiffness(const TyreParams& params, double fz);
// Peak friction of the unscaled tyre (lmu = 1), which peaks at D = mu_native Fz, -.
double NativeLongitudinalPeakFriction(const TyreParams& params, double fz);
double NativeLateralPeakFriction(const TyreParams& params, double fz);
// sigma_alpha, m (floored at 1 mm, as it vanishes with the load).
double LateralRelaxationLength(const TyreParams& params, double fz);

// Advances the relaxation state by `dt` (s) from the contact velocities and returns the forces of
// the updated state, including the low-speed damping, never more than mu_road * Fz in magnitude.
// Below v_low_mps the deflections are also bounded, so a tread at rest holds at most the
// deflection where its linear spring K / sigma reaches mu Fz. With Fz <= 0 forces and slips are
// zero and the deflections relax with airborne_relaxation_s.
TyreOutput StepTyre(const TyreParams& params, const TyreInput& input, double dt,
                    TyreSlipState* state);

}  // namespace teleopsim::physics
