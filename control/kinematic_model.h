#pragma once

#include "control/messages.h"
#include "physics/units.h"

namespace teleopsim::control {

// Nominal vehicle of the operator-side models (docs/design.md section 6.3): what the operator
// side believes about the car. It knows nothing of wind, mu or tyre slip.
struct KinematicModelParams {
  double wheelbase_m = 2.7;             // L, m
  double cg_to_rear_m = 1.4;            // lR, CG to rear axle, m
  double steer_ratio = 16.0;            // steering-wheel angle / road-wheel angle, 16
  double steer_rate_limit_dps = 360.0;  // actuator rate at the steering wheel, deg/s
  double max_road_wheel_rad = 35.0 * units::kRadPerDeg;  // road-wheel bound, rad (35 deg)
  double speed_gain = 1.5;                               // nominal speed loop toward V_ref, 1/s
  double max_accel_mps2 = 3.0;                           // speed-loop bound, m/s^2
  double max_decel_mps2 = 6.0;                           // speed-loop bound (positive), m/s^2
};

struct KinematicState {
  Pose2 X_WV;               // pose of the vehicle CG in W; yaw is continuous, never wrapped
  double speed = 0.0;       // forward speed at the CG, m/s
  double road_wheel = 0.0;  // road-wheel steering angle, rad
};

// Kinematic single-track (bicycle) model at the CG with a rate-limited steering actuator and a
// first-order, acceleration-bounded speed loop.
// | rate   | any: one call integrates dt (accurate for dt = 1 ms .. 10 ms)                     |
// | input  | road-wheel angle command, rad; V_ref, m/s (both held over the step)               |
// | state  | KinematicState: X_WV, speed, road-wheel angle                                     |
// | output | the state after dt                                                                |
//   slip beta = atan(lR tan(delta) / L); x' = v cos(yaw + beta); y' = v sin(yaw + beta);
//   yaw' = v cos(beta) tan(delta) / L; delta' = rate-limited toward clamp(cmd, +-max);
//   v' = clamp(speed_gain (V_ref - v), -max_decel, max_accel).
// The actuator (exact rate limiting) and the speed loop are integrated exactly; the pose by
// Simpson's rule on them, with the step split where the actuator reaches its target or the speed
// loop leaves saturation, so it is fourth order (a 10 ms step is within 1e-8 m of 1 ms over 10 s).
void StepKinematic(const KinematicModelParams& params, double road_wheel_cmd, double v_ref,
                   double dt, KinematicState* state);

// Slip angle of the CG velocity, rad.
double SlipAngle(const KinematicModelParams& params, double road_wheel);

// Road-wheel rate limit of the actuator, rad/s.
double RoadWheelRateLimit(const KinematicModelParams& params);

}  // namespace teleopsim::control
