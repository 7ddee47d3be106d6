#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/sim/run_log.h"
#include "app/sim/run_settings.h"
#include "control/nmpc.h"
#include "physics/track.h"
#include "physics/vehicle_params.h"

namespace teleopsim::app {

struct RegionMetrics {
  std::string region;
  double rms_cte_m = 0.0;  // time-weighted RMS cross-track error at the CG
  double max_cte_m = 0.0;
  double max_heading_err_rad = 0.0;
  double time_s = 0.0;          // time spent in the region (its completion time)
  double mean_speed_mps = 0.0;  // time-weighted
  bool reset = false;           // the region ended in a reset
};

// Wall-clock figures of one run: kept apart from the results, which never depend on them.
struct RunTiming {
  // The phases of one plant step, in order (docs/design.md section 1.1).
  enum class Phase { kSense, kDownlink, kOperator, kUplink, kVehicleController, kPlant, kRecord };
  static constexpr int kPhases = 7;
  static constexpr std::array<const char*, kPhases> kPhaseNames = {
      "sense", "downlink", "operator", "uplink", "vehicle_controller", "plant", "record"};
  std::array<double, kPhases> phase_s{};  // filled with --profile
  double wall_s = 0.0;
  double sim_s = 0.0;
  std::vector<double> solve_ms;  // NMPC solve times (SRPT)
};

struct RunResult {
  std::vector<RegionMetrics> regions;  // in track order
  RegionMetrics lap;                   // the whole run, region "lap"
  int resets = 0;
  bool finished = false;  // reached the end of the track (or end_s) within max_time_s
  std::vector<TimeseriesSample> timeseries;   // at record_rate_hz
  std::vector<NmpcSolveRecord> nmpc_solves;   // SRPT: every solve
  std::vector<HumanInputSample> human_input;  // human modes: every operator tick
  control::NmpcStats nmpc;                    // SRPT: solve and fallback counts
  RunTiming timing;
};

// What a video frame shows of the loop at one instant (app/scene_builder turns it into a
// render::FrameScene); the same struct is read back from a run's timeseries.csv to re-render.
struct FrameSample {
  double t = 0.0;
  control::Pose2 X_WV;       // the car (CG)
  double speed = 0.0;        // m/s
  double v_ref = 0.0;        // m/s
  double steer_wheel = 0.0;  // rad
  double road_wheel = 0.0;   // rad
  double cte = 0.0;          // m
  std::string region;
  double tau1 = 0.0, tau2 = 0.0;  // the command's transit, the frame's age, s
  double wind_across = 0.0;       // m/s, positive toward the road's left
  std::optional<control::Pose2> delayed, predicted, reference;
  std::vector<control::Pose2> nmpc_path;
  std::optional<double> lateral_capacity;  // SRPT: the grip estimate of the last solve, m/s^2
};

// Called at `rate_hz` of simulated time (never at machine speed), from t = 0, and at every
// `extra_times` (ascending, s; e.g. snapshots off the rate grid): once per plant step in which
// any of them falls due (FrameDue).
struct FrameHook {
  double rate_hz = 0.0;  // 0: no frames
  std::function<void(const FrameSample&)> on_frame;
  std::vector<double> extra_times;
};

// A frame meant for `t_frame` is taken at the first simulated time t at or past it; the slack
// absorbs the rounding of t_frame = k / rate.
inline bool FrameDue(double t_frame, double t) {
  return t + 1e-9 >= t_frame;
}

// The person's steering value in the human modes, in [-1, 1], asked at every operator tick
// (30 Hz) with the tick's time in s: the GUI's keyboard or gamepad, or a recorded input.
using HumanSteer = std::function<double(double t)>;

// One closed-loop run of the settings' mode over the track (docs/design.md sections 1 and 8):
// the multi-rate loop over the 1 ms plant step, advanced a step at a time (the GUI) or to the end
// (RunClosedLoop). `profile` times every phase. The track must outlive the run. The human modes
// need `human`; the others ignore it. Throws std::invalid_argument for a human mode without it.
class ClosedLoopRun {
 public:
  ClosedLoopRun(const physics::Track& track, const physics::VehicleParams& vehicle,
                const RunSettings& settings, bool profile = false, FrameHook frames = {},
                HumanSteer human = {}, const RunProbes& probes = {});
  ~ClosedLoopRun();
  ClosedLoopRun(const ClosedLoopRun&) = delete;
  ClosedLoopRun& operator=(const ClosedLoopRun&) = delete;

  // One plant step with whatever blocks fall due in it; false once the run is over (the track
  // driven or max_time_s reached), after which Step does nothing.
  bool Step();
  bool done() const;
  double time() const;  // simulated time, s
  // What a frame would show now.
  FrameSample Sample() const;
  // Solve times so far (SRPT), ms.
  const std::vector<double>& solve_ms() const;
  // The metrics and logs so far; ends the run (call once).
  RunResult Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

RunResult RunClosedLoop(const physics::Track& track, const physics::VehicleParams& vehicle,
                        const RunSettings& settings, bool profile, const FrameHook& frames = {},
                        HumanSteer human = {}, const RunProbes& probes = {});

}  // namespace teleopsim::app
