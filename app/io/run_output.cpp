#include "app/io/run_output.h"

#include <algorithm>
#include <cstdio>

#include "app/io/atomic_file.h"
#include "app/io/experiment_id.h"
#include "app/io/run_csv.h"
#include "app/io/run_directory.h"
#include "app/io/version.h"

namespace teleopsim::app {

namespace {

nlohmann::ordered_json MetricsJson(const RegionMetrics& m) {
  return {{"region", m.region},       {"rms_cte_m", m.rms_cte_m},
          {"max_cte_m", m.max_cte_m}, {"max_heading_err_rad", m.max_heading_err_rad},
          {"time_s", m.time_s},       {"mean_speed_mps", m.mean_speed_mps},
          {"reset", m.reset}};
}

}  // namespace

void WriteResolvedConfig(const Config& config, const std::filesystem::path& dir) {
  WriteFileAtomic(dir / "config.resolved.toml", config.ToToml());
}

RunOutput DescribeRun(const RunResult& result, const RunSettings& settings,
                      const physics::Track& track, const std::string& vehicle_name) {
  RunOutput out;
  nlohmann::ordered_json& s = out.summary;
  s["mode"] = settings.mode.name;
  s["speed_kmh"] = settings.speed_kmh;
  s["seed"] = settings.seed;
  s["track"] = track.def().name;
  s["vehicle"] = vehicle_name;
  s["finished"] = result.finished;
  s["resets"] = result.resets;
  s["sim_time_s"] = result.timing.sim_s;
  s["lap"] = MetricsJson(result.lap);
  s["regions"] = nlohmann::ordered_json::array();
  out.regions_csv = "region,s_start,s_end,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset\n";
  for (std::size_t i = 0; i < result.regions.size(); ++i) {
    const RegionMetrics& m = result.regions[i];
    s["regions"].push_back(MetricsJson(m));
    char row[256];
    std::snprintf(row, sizeof row, "%s,%.4f,%.4f,%.6f,%.6f,%.4f,%.5f,%d\n", m.region.c_str(),
                  track.regions()[i].s_start, track.regions()[i].s_end, m.rms_cte_m, m.max_cte_m,
                  m.time_s, m.mean_speed_mps, m.reset ? 1 : 0);
    out.regions_csv += row;
  }
  if (settings.mode.driver == DriverKind::kReferencePose) {
    // deterministic counts here; the solve times are wall-clock and live in timing.json
    const control::NmpcStats& n = result.nmpc;
    const double solves = std::max(1, n.solves);
    s["nmpc"] = {{"solves", n.solves},
                 {"converged_fraction", n.converged / solves},
                 {"capped_fraction", n.capped / solves},
                 {"failed_fraction", n.failed / solves},
                 {"mean_iterations", static_cast<double>(n.iterations) / solves},
                 {"max_iterations", n.max_iterations_seen},
                 {"fallbacks", n.shifted_plan + n.safe_tracker + n.cold_starts},
                 {"shifted_plan", n.shifted_plan},
                 {"safe_tracker", n.safe_tracker},
                 {"cold_starts", n.cold_starts}};
  }
  s["versions"] = {{"teleopsim", Version()}, {"revision", Revision()}};

  out.timing["wall_s"] = result.timing.wall_s;
  out.timing["sim_s"] = result.timing.sim_s;
  out.timing["real_time_factor"] =
      result.timing.wall_s > 0.0 ? result.timing.sim_s / result.timing.wall_s : 0.0;
  nlohmann::ordered_json phases;
  for (int p = 0; p < RunTiming::kPhases; ++p) {
    phases[RunTiming::kPhaseNames[p]] = result.timing.phase_s[p];
  }
  out.timing["phase_s"] = phases;
  if (!result.timing.solve_ms.empty()) {
    std::vector<double> ms = result.timing.solve_ms;
    std::sort(ms.begin(), ms.end());
    auto quantile = [&](double q) {
      return ms[std::min(ms.size() - 1,
                         static_cast<std::size_t>(q * static_cast<double>(ms.size())))];
    };
    out.timing["nmpc_solve_ms"] = {{"median", quantile(0.5)},
                                   {"p90", quantile(0.9)},
                                   {"p99", quantile(0.99)},
                                   {"max", ms.back()}};
  }
  return out;
}

void WriteRunFiles(const std::filesystem::path& dir, const RunOutput& output,
                   const RunResult& result, const Config& config) {
  WriteResolvedConfig(config, dir);
  WriteFileAtomic(dir / "timeseries.csv", FormatTimeseries(result.timeseries));
  WriteFileAtomic(dir / "regions.csv", output.regions_csv);
  if (!result.nmpc_solves.empty())
    WriteFileAtomic(dir / "nmpc.csv", FormatNmpcLog(result.nmpc_solves));
  if (!result.human_input.empty())
    WriteFileAtomic(dir / "human_input.csv", FormatHumanInput(result.human_input));
  WriteFileAtomic(dir / "timing.json", output.timing.dump(2) + "\n");
  WriteFileAtomic(dir / "summary.json", output.summary.dump(2) + "\n");
}

void WriteRunDirectory(const std::filesystem::path& dir, const RunOutput& output,
                       const RunResult& result, const Config& config) {
  RunDirectoryWriter writer(dir);
  WriteRunFiles(writer.staging(), output, result, config);
  writer.Commit(ExperimentId(config));
}

}  // namespace teleopsim::app
