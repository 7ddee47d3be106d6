#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "app/config/config.h"
#include "app/sim/closed_loop.h"

namespace teleopsim::app {

// The run directory of docs/design.md section 8.4. Deterministic files (summary.json,
// regions.csv, timeseries.csv, config.resolved.toml) depend only on the inputs and seed;
// wall-clock figures go to timing.json alone.
struct RunOutput {
  nlohmann::ordered_json summary;
  std::string regions_csv;  // region,s_start,s_end,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset
  nlohmann::ordered_json timing;
};

RunOutput DescribeRun(const RunResult& result, const RunSettings& settings,
                      const physics::Track& track, const std::string& vehicle_name);
// Writes config.ToToml() to dir/config.resolved.toml atomically: the file that repeats a run.
void WriteResolvedConfig(const Config& config, const std::filesystem::path& dir);

// Writes the run's files into `dir` (a RunDirectoryWriter's staging directory), each atomically.
void WriteRunFiles(const std::filesystem::path& dir, const RunOutput& output,
                   const RunResult& result, const Config& config);

// The whole run directory at once (run_directory.h): the files, then the manifest with the
// configuration's ExperimentId, swapped in for `dir`.
void WriteRunDirectory(const std::filesystem::path& dir, const RunOutput& output,
                       const RunResult& result, const Config& config);

}  // namespace teleopsim::app
