#pragma once

#include <limits>
#include <memory>
#include <string_view>
#include <vector>

#include "control/messages.h"
#include "physics/units.h"

namespace teleopsim::control {

// On-board NMPC of SRPT (paper section II-C, docs/design.md section 7). Scaling: each weight is
// 1 / (the error one unit of cost stands for)^2, the stage terms integrated over the 1 s horizon,
// so with the defaults a unit of cost is a terminal lateral or heading miss of 0.18 m or 0.18 rad
// (w_lat = w_yaw = 30), or 0.32 rad/s of steering rate held for the whole horizon (w_steer_rate
// 10): a 0.1 m or 0.1 rad miss costs 0.3, a third of holding 0.3 rad/s (0.9). The longitudinal
// weight is low because a delayed reference lies V * tau beyond the horizon's reach; it still pulls
// the car forward, and speed slows only where the lateral and heading terms gain by it.
struct NmpcParams {
  // Horizon and prediction model (kinematic single track at the CG, see nmpc_problem.h).
  int intervals = 50;         // N shooting intervals; Solve is called once per interval
  double horizon_s = 1.0;     // s
  double wheelbase_m = 2.7;   // L, m
  double cg_to_rear_m = 1.4;  // lR, m
  // Bounds.
  double max_road_wheel_rad = 35.0 * units::kRadPerDeg;  // |delta|, rad (35 deg)
  // Steering actuator at the road wheel: 360 deg/s at the steering wheel / ratio 16, rad/s.
  double max_steer_rate_radps = 22.5 * units::kRadPerDeg;
  double max_accel_mps2 = 3.0;  // m/s^2
  double max_decel_mps2 = 6.0;  // positive, m/s^2
  // Cost weights.
  double w_lon = 1.0;  // terminal longitudinal error, 1/m^2
  // w_lat and w_yaw: fixed by `teleopsim tune --driver srpt` (docs/design.md section 7.9)
  double w_lat = 30.0;         // terminal lateral error, 1/m^2
  double w_yaw = 30.0;         // terminal heading error, 1/rad^2 (as 2 (1 - cos), ~ error^2)
  double w_steer_rate = 10.0;  // steering rate, 1/((rad/s)^2 s)
  double w_accel = 0.5;        // acceleration, 1/((m/s^2)^2 s)
  double w_speed = 1.0;        // speed minus V_ref, 1/((m/s)^2 s)
  // Solver: the iteration caps and the step tolerances are the compute budget (deterministic,
  // never wall time). Real-time iteration with more where it matters: a warm solve takes one
  // Newton step from the shifted warm start and goes on (up to max_iterations) until a full step
  // (no line-search cut) changed no variable by more than step_tol (max norm, each variable in
  // its own unit: m, rad, m/s, rad/s, m/s^2; the acceleration's step is the largest in 97 % of
  // solves). Near the friction limit, where the warm start asks at some interval for at least
  // near_limit_share of the estimated lateral capacity (GripFactor down 3 %: the model is
  // strongly nonlinear there and one Newton step lands far from the converged plan), the
  // tolerance is near_limit_step_tol. Replay of a 26 km/h delay-srpt lap
  // (tools/bench/nmpc_replay_bench.cpp), plans within 5 cm of the converged one: one step only
  // 88 %; step_tol 0.2 alone, cap 4: 98.2 % (misses all in G's slide, 20-60 iterations from
  // converged); step_tol 0.05 everywhere 99.5 % but the median solve takes 2 steps (a lap 25 %
  // slower); this budget 99.6 %, median 0.68 ms, p99 3.9 ms, a lap at 17x real time.
  int max_iterations = 12;            // warm solves
  int cold_max_iterations = 50;       // cold solves (first, after Reset, after the safe tracker)
  double tol = 1e-6;                  // Ipopt tol (scaled NLP error)
  double acceptable_tol = 1e-4;       // Ipopt acceptable_tol
  double step_tol = 0.2;              // warm solves stop after a step of at most this; 0 off
  double near_limit_share = 0.6;      // share of the lateral capacity counted as near the limit
  double near_limit_step_tol = 0.02;  // step_tol there; 0 = run to Ipopt's tolerance
  int max_consecutive_failures = 3;   // failed solves in a row before the safe tracker
  double realtime_deadline_ms = 0.0;  // wall-clock budget per solve, ms; 0 = off (experiments)
  // Warm start (docs/design.md section 7.5, measured): start near the previous solution's
  // barrier and keep its iterate and multipliers almost where they are. A warm plan at mu 1e-5
  // holds v ~0.01 m/s under a binding V_ref.
  double warm_mu_init = 1e-5;     // Ipopt mu_init of a warm solve (a cold one: Ipopt's 0.1)
  double warm_start_push = 1e-6;  // Ipopt warm_start_{bound,slack_bound,mult_bound}_{push,frac}
  // Safe tracker (fallback): pure pursuit to the reference point, gentle speed change.
  double safe_speed_mps = 3.0;   // capped by V_ref, m/s
  double safe_accel_mps2 = 2.0;  // bound of its speed change, m/s^2
};

// What the vehicle measures or estimates from its own sensors (never the track, mu or wind).
struct NmpcMeasurement {
  Pose2 X_WV;                     // CG pose from localisation; any yaw wrapping
  double speed = 0.0;             // CG speed (forward speed within cos(beta)), m/s
  double road_wheel = 0.0;        // road-wheel angle, rad
  double yaw_rate_offset = 0.0;   // estimated constant yaw-rate disturbance d_r, rad/s
  double lateral_velocity = 0.0;  // estimated constant lateral velocity d_vy (body frame), m/s
  // estimated lateral-acceleration capacity a_max (friction), m/s^2; infinity: no limit
  double lateral_capacity = std::numeric_limits<double>::infinity();
};

// The newest received reference (uplink message).
struct NmpcReference {
  Pose2 X_WR;          // reference pose in W
  double v_ref = 0.0;  // operator's speed limit, m/s (hard bound of the plan)
};

enum class NmpcStatus {
  kConverged,  // Solve_Succeeded or Solved_To_Acceptable_Level
  kCapped,     // stopped by the budget (cap, step tolerance, deadline): the iterate is used
  kFailed,     // anything else: a fallback produced the command
};

// What produced the command.
enum class NmpcFallback {
  kNone,         // the solver's solution, warm started (or the first cold solve)
  kShiftedPlan,  // solve failed: the previous plan shifted by the elapsed intervals
  kSafeTracker,  // max_consecutive_failures in a row: pure pursuit to the reference
  kColdStart,    // the solve after the safe tracker, restarted cold, succeeded
};

// The names nmpc.csv writes: "converged", "capped", "failed"; "none", "shifted_plan",
// "safe_tracker", "cold_start".
const char* ToString(NmpcStatus status);
const char* ToString(NmpcFallback fallback);

struct NmpcOutput {
  double road_wheel_cmd = 0.0;  // road-wheel angle after one interval, rad
  double accel_cmd = 0.0;       // acceleration request over the first interval, m/s^2
  NmpcStatus status = NmpcStatus::kFailed;
  NmpcFallback fallback = NmpcFallback::kNone;
  int iterations = 0;       // Ipopt iterations of this solve
  std::vector<Pose2> path;  // predicted CG poses at the N + 1 nodes (node 0 = measured)
  double solve_ms = 0.0;    // wall time of Solve, ms; never feeds back into results
};

// Cumulative over the controller's life (Reset keeps them).
struct NmpcStats {
  int solves = 0;
  int converged = 0;
  int capped = 0;
  int failed = 0;
  int shifted_plan = 0;      // commands from the shifted plan
  int safe_tracker = 0;      // commands from the safe tracker
  int cold_starts = 0;       // cold restarts attempted after the safe tracker
  long long iterations = 0;  // sum over solves
  int max_iterations_seen = 0;
};

// Where Nmpc::ProbeConverged stops a warm solve.
enum class ProbeStop {
  kIpoptTolerance,  // converged (or the probe's cap)
  kStepRules,       // as the controller's budgeted solves: step_tol, near_limit_step_tol
};

// The controller block: solver wrapper, warm start, status, fallback chain and statistics.
// | rate   | once per interval, 50 Hz (horizon_s / intervals)                                  |
// | input  | NmpcMeasurement (state and disturbance estimates), NmpcReference (newest)         |
// | state  | Ipopt application and problem (reused), the last good primal-dual solution and    |
// |        | its age in intervals, consecutive failures, whether the next solve starts cold    |
// | output | NmpcOutput: road-wheel command, acceleration request, predicted path, status      |
//
// Warm start: the last good primal-dual solution shifted by the elapsed intervals (the last input
// and multipliers duplicated, the new tail integrated), node 0 set to the measurement, its yaw
// moved by whole turns to the measurement's wrapping; mu_init warm_mu_init, pushes warm_start_push.
// Cold start: the measurement rolled out with zero inputs, Ipopt's own multipliers and mu_init.
// Fallback on a failed solve: the last good plan shifted by the elapsed intervals; at the
// max_consecutive_failures-th failure in a row (or with no plan, or one a horizon old) the safe
// tracker, pure pursuit to the newest reference point with a gentle change to a safe speed, after
// which the next solve restarts cold (and a failed cold restart falls back to it again).
// The commands are the first interval of the plan in use applied to the measured state, so they
// respect the rate and input bounds exactly even for a capped iterate whose gaps are still open.
// Results depend only on the inputs' sequence, except in realtime mode (realtime_deadline_ms > 0).
// Ipopt and MUMPS are not thread-safe: drive all controllers of a process from one thread (sweeps
// run processes).
class Nmpc {
 public:
  explicit Nmpc(const NmpcParams& params);
  ~Nmpc();
  Nmpc(const Nmpc&) = delete;
  Nmpc& operator=(const Nmpc&) = delete;

  NmpcOutput Solve(const NmpcMeasurement& measurement, const NmpcReference& reference);

  // Benchmark and analysis hook: the problem the next Solve(measurement, reference) would solve,
  // from the same start (the shifted warm start, or the cold rollout when that solve would be
  // cold), with the controller's options but up to `max_iterations` iterations (warm or cold),
  // to Ipopt's tolerance or, with ProbeStop::kStepRules, the controller's step tolerances; no
  // realtime deadline and no forced failure. It uses an Ipopt application and problem of its own
  // and changes nothing of the controller, so later solves are bit-identical to a run without
  // probes. The output's fallback is kNone; its path is empty when the probe fails.
  NmpcOutput ProbeConverged(const NmpcMeasurement& measurement, const NmpcReference& reference,
                            int max_iterations, ProbeStop stop = ProbeStop::kIpoptTolerance) const;

  // Flushes the warm start and the failure count (vehicle reset); the next solve is cold.
  void Reset();

  // Test hook: the next `count` solves fail inside Ipopt (the problem refuses to evaluate).
  void ForceFailures(int count);

  const NmpcStats& stats() const;
  const NmpcParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Throws std::invalid_argument for an Ipopt option that needs Ipopt's CPU timing (max_cpu_time,
// print_timing_statistics, timing_statistics; any case, as Ipopt matches names): control/nmpc.cpp
// replaces that timing by a stub reading 0 (docs/design.md section 12), so such an option would
// never act. Every option the controller sets passes through it.
void CheckIpoptOption(std::string_view name);

}  // namespace teleopsim::control
