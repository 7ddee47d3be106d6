#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/sim/closed_loop.h"

namespace teleopsim::app {

// A finished run directory's summary.json, for setting runs side by side: a human drive against
// the driver models, one seed or delay setting against another.
struct RunSummary {
  std::filesystem::path dir;
  std::string mode;
  double speed_kmh = 0.0;
  std::uint64_t seed = 0;
  std::string track;
  bool finished = false;
  int resets = 0;
  double sim_time_s = 0.0;
  std::vector<RegionMetrics> regions;  // in track order
  RegionMetrics lap;
};

// Throws std::runtime_error naming the file when summary.json is missing or malformed.
RunSummary ReadRunSummary(const std::filesystem::path& dir);

// "mode V_ref km/h sSEED", the run's name in tables.
std::string RunLabel(const RunSummary& run);

// A Markdown table: one row per region and the lap, one column per run, each cell the RMS
// cross-track error and completion time ("R" for a region that ended in a reset). Throws
// std::runtime_error when the runs are on different tracks (their regions differ).
std::string ComparisonTable(const std::vector<RunSummary>& runs);
// The same figures as CSV, one row per run and region:
// run,mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset
std::string ComparisonCsv(const std::vector<RunSummary>& runs);

}  // namespace teleopsim::app
