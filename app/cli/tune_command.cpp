#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "app/cli/commands.h"
#include "app/cli/flag_checks.h"
#include "app/cli/progress.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/atomic_file.h"
#include "app/io/run_output.h"
#include "app/sim/closed_loop.h"
#include "control/gains_table.h"
#include "physics/units.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

// The paper's procedure (section II-B): each driver's gain per speed is the one with the least
// RMS cross-track error at the CG over region A, with no delay; k2 stays 0.9 s. The gains are
// then frozen for every mode.
struct TuneOptions {
  ConfigOptions config;
  std::string driver;
  std::vector<double> speeds_kmh = {14, 16, 18, 20, 22, 24, 26};
  int points = 48;  // gains per speed, log-spaced
  fs::path out;
};

struct Grid {
  const char* mode;
  const char* gain;
  double lo, hi;
  const char* gains_key;
};

Grid GridFor(const std::string& driver) {
  if (driver == "lookahead")
    return {"nodelay-lookahead", "k1", 0.005, 1.0, "driver.lookahead.gains_file"};
  return {"nodelay-stanley", "k", 0.05, 20.0, "driver.stanley.gains_file"};
}

// SRPT's NMPC weights, by the same rule: one set for every speed, the terminal lateral and
// heading weights that give the least RMS error at the CG over region A with no delay, averaged
// over the speeds, among the sets that keep the mean speed there within 10 % of V_ref (a car that
// crawls tracks trivially well) and need no reset. The other weights keep their defaults.
int TuneSrpt(const TuneOptions& o) {
  constexpr double kMinSpeedShare = 0.9;
  const std::vector<double> lateral = {30.0, 100.0, 300.0};
  const std::vector<double> heading = {30.0, 100.0, 300.0, 1000.0};
  const Config config = o.config.Resolve(BuildSchema(), {"run.mode=nodelay-srpt"});
  RunSettings base = RunSettingsFrom(config);
  const physics::VehicleParams vehicle = VehicleParamsFrom(config);
  const physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  RequireWritableDirectory(o.out);
  base.end_s = track.regions().front().s_end;
  std::string curves = "w_lat,w_yaw,speed_kmh,rms_cte_m,mean_speed_mps,reset\n";
  double best = std::numeric_limits<double>::infinity(), best_lat = 0.0, best_yaw = 0.0;
  Progress progress("tune srpt", lateral.size() * heading.size() * o.speeds_kmh.size());
  for (double w_lat : lateral) {
    for (double w_yaw : heading) {
      double sum = 0.0;
      bool admissible = true;
      for (double v : o.speeds_kmh) {
        RunSettings s = base;
        s.speed_kmh = v;
        s.srpt.nmpc.w_lat = w_lat;
        s.srpt.nmpc.w_yaw = w_yaw;
        const RunResult r = RunClosedLoop(track, vehicle, s, false);
        const RegionMetrics& a = r.regions.front();
        char row[128];
        std::snprintf(row, sizeof row, "%g,%g,%g,%.6f,%.5f,%d\n", w_lat, w_yaw, v, a.rms_cte_m,
                      a.mean_speed_mps, r.resets > 0 ? 1 : 0);
        curves += row;
        sum += a.rms_cte_m;
        admissible = admissible && r.resets == 0 &&
                     a.mean_speed_mps >= kMinSpeedShare * v / units::kKmhPerMps;
        progress.Step("w_lat " + std::to_string(static_cast<int>(w_lat)) + " w_yaw " +
                      std::to_string(static_cast<int>(w_yaw)));
      }
      const double mean = sum / static_cast<double>(o.speeds_kmh.size());
      if (admissible && mean < best) {
        best = mean;
        best_lat = w_lat;
        best_yaw = w_yaw;
      }
    }
  }
  progress.Finish();
  if (!(best_lat > 0.0))
    throw std::runtime_error("tune srpt: no admissible weights");
  char toml[256];
  std::snprintf(toml, sizeof toml,
                "# NMPC terminal weights: least mean RMS error over region A, no delay "
                "(teleopsim tune --driver srpt)\n[nmpc]\nw_lat = %g\nw_yaw = %g\n",
                best_lat, best_yaw);
  WriteFileAtomic(o.out / "tuning_srpt.csv", curves);
  WriteFileAtomic(o.out / "srpt.toml", toml);
  WriteResolvedConfig(config, o.out);
  std::printf("w_lat = %g, w_yaw = %g: mean RMS %.4f m over region A\n", best_lat, best_yaw, best);
  std::printf("wrote %s/{tuning_srpt.csv,srpt.toml}\n", o.out.string().c_str());
  return 0;
}

int Tune(const TuneOptions& o) {
  // everything is checked before any work starts
  CheckSpeeds(BuildSchema(), "--speeds", o.speeds_kmh);
  if (!std::is_sorted(o.speeds_kmh.begin(), o.speeds_kmh.end(), std::less_equal<>())) {
    throw ConfigError("--speeds: must increase (the gains table is looked up by speed)");
  }
  if (o.driver == "srpt")
    return TuneSrpt(o);
  if (o.points < 3)
    throw ConfigError("--points " + std::to_string(o.points) + ": must be at least 3");
  CheckRunCount("--speeds x --points", o.speeds_kmh.size() * static_cast<std::size_t>(o.points));
  const Grid grid = GridFor(o.driver);
  const Config config = o.config.Resolve(BuildSchema(), {std::string("run.mode=") + grid.mode});
  RunSettings base = RunSettingsFrom(config);
  const physics::VehicleParams vehicle = VehicleParamsFrom(config);
  const physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  const std::string region = track.regions().front().name;
  RequireWritableDirectory(o.out);
  const fs::path gains_file = config.GetPath(grid.gains_key);
  RequireWritableDirectory(gains_file.parent_path());
  base.end_s = track.regions().front().s_end;

  std::string curves = "speed_kmh,gain,rms_cte_m,max_cte_m,reset\n";
  std::vector<double> best_gains;
  Progress progress("tune " + o.driver, o.speeds_kmh.size() * static_cast<std::size_t>(o.points));
  for (double v : o.speeds_kmh) {
    double best = std::numeric_limits<double>::infinity(), best_gain = 0.0;
    for (int i = 0; i < o.points; ++i) {
      const double gain = grid.lo * std::pow(grid.hi / grid.lo, i / (o.points - 1.0));
      RunSettings s = base;
      s.speed_kmh = v;
      s.gain_override = gain;
      const RunResult r = RunClosedLoop(track, vehicle, s, false);
      const RegionMetrics& a = r.regions.front();
      char row[128];
      std::snprintf(row, sizeof row, "%g,%.6g,%.6f,%.6f,%d\n", v, gain, a.rms_cte_m, a.max_cte_m,
                    r.resets > 0 ? 1 : 0);
      curves += row;
      // a gain whose run was reset in region A does not count, however short its record
      if (r.resets == 0 && a.rms_cte_m < best) {
        best = a.rms_cte_m;
        best_gain = gain;
      }
      progress.Step(std::string(grid.gain) + " at " + std::to_string(static_cast<int>(v)) +
                    " km/h");
    }
    if (!(best_gain > 0.0)) {
      throw std::runtime_error("tune: no gain drives region " + region + " at " +
                               std::to_string(v) + " km/h without a reset");
    }
    best_gains.push_back(best_gain);
  }
  progress.Finish();
  const control::GainsTable table(o.driver, grid.gain, o.speeds_kmh, best_gains);
  const std::string toml = table.ToToml(
      std::string(grid.gain) + " of the " + o.driver + " driver per V_ref: least RMS cross-track " +
      "error at the CG over region " + region + " of track '" + track.def().name +
      "', no delay (teleopsim tune --driver " + o.driver + ")");
  WriteFileAtomic(o.out / ("tuning_" + o.driver + ".csv"), curves);
  WriteFileAtomic(o.out / (o.driver + ".toml"), toml);
  WriteFileAtomic(gains_file, toml);
  WriteResolvedConfig(config, o.out);
  for (std::size_t i = 0; i < best_gains.size(); ++i) {
    std::printf("%g km/h: %s = %.4g\n", o.speeds_kmh[i], grid.gain, best_gains[i]);
  }
  std::printf("wrote %s and %s/{tuning_%s.csv,%s.toml}\n", gains_file.string().c_str(),
              o.out.string().c_str(), o.driver.c_str(), o.driver.c_str());
  return 0;
}

}  // namespace

CommandRunner AddTuneCommand(CLI::App& app) {
  auto options = std::make_shared<TuneOptions>();
  CLI::App* cmd = app.add_subcommand(
      "tune", "tune a driver's gain per speed on region A with no delay (writes the gains file)");
  cmd->add_option("--driver", options->driver, "lookahead, stanley or srpt (the NMPC weights)")
      ->required()
      ->check(CLI::IsMember({"lookahead", "stanley", "srpt"}));
  cmd->add_option("--speeds", options->speeds_kmh, "V_ref values, km/h")->delimiter(',');
  cmd->add_option("--points", options->points, "gains tried per speed")->capture_default_str();
  options->config.AddTo(*cmd);
  cmd->add_option("--out", options->out, "directory for the tuning curves")->required();
  return [cmd, options] { return *cmd ? Tune(*options) : -1; };
}

}  // namespace teleopsim::app
