#pragma once

#include <array>
#include <string>
#include <vector>

#include "app/run_settings.h"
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
  static constexpr int kPhases = 7;
  static constexpr std::array<const char*, kPhases> kPhaseNames = {
      "sense", "downlink", "operator", "uplink", "vehicle_controller", "plant", "record"};
  std::array<double, kPhases> phase_s{};  // filled with --profile
  double wall_s = 0.0;
  double sim_s = 0.0;
};

struct RunResult {
  std::vector<RegionMetrics> regions;  // in track order
  RegionMetrics lap;                   // the whole run, region "lap"
  int resets = 0;
  bool finished = false;  // reached the end of the track (or end_s) within max_time_s
  std::string timeseries_csv;
  RunTiming timing;
};

// The timeseries columns of DESIGN.md section 8, in order.
extern const char* const kTimeseriesHeader;

// One closed-loop run of the settings' mode over the track (DESIGN.md sections 1 and 8): the
// multi-rate loop over the 1 ms plant step. `profile` times every phase.
RunResult RunClosedLoop(const physics::Track& track, const physics::VehicleParams& vehicle,
                        const RunSettings& settings, bool profile);

}  // namespace teleopsim::app
