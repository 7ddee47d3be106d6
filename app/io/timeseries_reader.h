#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/sim/closed_loop.h"
#include "control/messages.h"
#include "physics/track.h"
#include "physics/vehicle_params.h"

namespace teleopsim::app {

// A 100 Hz row of timeseries.csv is read as the FrameSample it logged (SI units); the run's
// V_ref and the NMPC paths are filled in when a frame is sampled.
using TimeseriesRow = FrameSample;

// One row of nmpc.csv: when the solve ran and the path it predicted.
struct NmpcSolve {
  double t = 0.0;
  double solve_ms = 0.0;                   // wall time of the solve, ms
  std::vector<control::Pose2> path;        // yaw 0: the file keeps positions only
  std::optional<double> lateral_capacity;  // the grip estimate, m/s^2 (files since it was added)
};

// The parsers behind RecordedRun::Read. Throw std::runtime_error naming the file, the line and
// the column of the first malformed field.
std::vector<TimeseriesRow> ParseTimeseries(const std::string& text, const std::string& file);
std::vector<NmpcSolve> ParseNmpc(const std::string& text, const std::string& file);

// A finished run directory read back to re-render it without simulating: the timeseries (and
// NMPC paths), summary.json's mode, V_ref, names and simulated time, and the track and car of
// its config.resolved.toml.
class RecordedRun {
 public:
  // Throws std::runtime_error naming the file for a missing or malformed one.
  static RecordedRun Read(const std::filesystem::path& dir);

  // The loop at time t: the pose, speed, steering, cte and wind interpolated between the rows
  // around t (the earlier row across a reset); the rest as the row at or before t showed it;
  // the path of the latest NMPC solve at or before t.
  FrameSample SampleAt(double t) const;
  // The solve time of the latest NMPC solve at or before t, ms; nullopt for a mode without one.
  std::optional<double> SolveMsAt(double t) const;

  const std::string& mode() const { return mode_; }
  const std::string& track_name() const { return track_name_; }
  const std::string& vehicle_name() const { return vehicle_name_; }
  double sim_time_s() const { return sim_time_s_; }
  const physics::Track& track() const { return track_; }
  const physics::VehicleParams& vehicle() const { return vehicle_; }

 private:
  const NmpcSolve* SolveAt(double t) const;  // latest at or before t, or null

  RecordedRun(physics::Track track, physics::VehicleParams vehicle)
      : track_(std::move(track)), vehicle_(std::move(vehicle)) {}

  std::string mode_, track_name_, vehicle_name_;
  double v_ref_mps_ = 0.0;
  double sim_time_s_ = 0.0;
  physics::Track track_;
  physics::VehicleParams vehicle_;
  std::vector<TimeseriesRow> rows_;
  std::vector<NmpcSolve> solves_;
};

}  // namespace teleopsim::app
