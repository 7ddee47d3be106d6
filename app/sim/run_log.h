#pragma once

#include <optional>
#include <string>
#include <vector>

#include "control/messages.h"
#include "control/nmpc.h"

namespace teleopsim::app {

// What the closed loop logs, as values in SI units (rad, m, s): app/io/run_csv writes them as
// the run directory's CSV files (docs/design.md section 8.4). The loop formats no text.

// One row of timeseries.csv, taken every 1 / record_rate_hz of simulated time (100 Hz).
struct TimeseriesSample {
  double t = 0.0;  // s, at the end of the step
  double s = 0.0;  // arc length of the CG's projection on the centreline, m
  std::string region;
  double x = 0.0, y = 0.0, z = 0.0;            // CG in the world, m
  double roll = 0.0, pitch = 0.0, yaw = 0.0;   // rad
  double v = 0.0;                              // forward speed, m/s
  double steer_wheel = 0.0, road_wheel = 0.0;  // rad
  double cte = 0.0;                            // cross-track error, m (left positive)
  double heading_err = 0.0;                    // rad
  double tau1 = 0.0;                           // the command in use: its transit, s
  double tau2_transit = 0.0, tau2_age = 0.0;   // the frame in use: transit and age, s
  std::optional<control::Pose2> delayed;       // the pose the operator is shown (delay modes)
  std::optional<control::Pose2> predicted;     // the Smith-predicted pose (smith modes)
  std::optional<control::Pose2> reference;     // the reference pose in use (SRPT)
  double wind_across = 0.0;                    // m/s, positive toward the road's left
};

// One row of nmpc.csv: an NMPC solve (SRPT), 50 Hz.
struct NmpcSolveRecord {
  double t = 0.0;  // s
  control::NmpcStatus status = control::NmpcStatus::kConverged;
  int iterations = 0;
  control::NmpcFallback fallback = control::NmpcFallback::kNone;
  double solve_ms = 0.0;                 // wall clock: the one field that is not a result
  double road_wheel_cmd = 0.0;           // rad
  double accel_cmd = 0.0;                // m/s^2
  double yaw_rate_offset = 0.0;          // the estimator's, rad/s
  double lateral_velocity_offset = 0.0;  // m/s
  double lateral_capacity = 0.0;         // m/s^2
  std::vector<control::Pose2> path;      // the predicted CG poses
};

// One row of human_input.csv: the person's steering value at an operator tick (30 Hz).
struct HumanInputSample {
  double t = 0.0;      // s
  double steer = 0.0;  // [-1, 1]
};

}  // namespace teleopsim::app
