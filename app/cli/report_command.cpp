#include <cstdio>
#include <cstdlib>

#include "app/cli/commands.h"
#include "app/cli/process_pool.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/data_dir.h"
#include "app/config/vehicle_keys.h"
#include "app/io/atomic_file.h"
#include "app/io/track_report.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

// `teleopsim report SWEEP_DIR`: the inputs the figures need that a sweep does not write (the
// track report, the drivers' tuning curves, recomputed into the report folder so the committed
// gains stay untouched), then tools/report.py for the figures, report.md and report.html.
struct ReportOptions {
  fs::path sweep;
  bool retune = false;
};

int Report(const ReportOptions& o) {
  const fs::path config_file = o.sweep / "config.resolved.toml";
  if (!fs::exists(o.sweep / "summary.csv") || !fs::exists(config_file)) {
    throw std::runtime_error("'" + o.sweep.string() +
                             "' is not a sweep directory (no summary.csv or config.resolved.toml)");
  }
  const fs::path script = ReportScript();
  if (!fs::exists(script))
    throw std::runtime_error("missing " + script.string());
  // Debian's python3 has the packages tools/setup installs; a pyenv or venv python3 first on
  // PATH may not
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  if (std::system((python + " -c 'import matplotlib, numpy' > /dev/null 2>&1").c_str()) != 0) {
    throw std::runtime_error(
        "the report needs python3 with matplotlib and numpy: apt-get install python3-matplotlib "
        "python3-numpy (or run tools/setup)");
  }
  const fs::path report = o.sweep / "report";
  RequireWritableDirectory(report);
  // the track of the sweep, as its runs drove it
  const Config config = ResolveWithVehicle(BuildSchema(), config_file, {});
  const physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  WriteTrackReport(BuildTrackReport(track, SteerRateParamsFrom(config),
                                    config.GetFloatList("steer_rate.speeds_kmh")),
                   report / "track");
  // the tuning curves, in parallel worker processes
  const fs::path tuning = report / "tuning";
  std::vector<Job> jobs;
  for (const char* driver : {"lookahead", "stanley"}) {
    if (!o.retune && fs::exists(tuning / ("tuning_" + std::string(driver) + ".csv")))
      continue;
    fs::create_directories(tuning);
    jobs.push_back({{"tune", "--driver", driver, "--config", config_file.string(), "--set",
                     "driver." + std::string(driver) +
                         ".gains_file=" + (tuning / (std::string(driver) + "_gains.toml")).string(),
                     "--out", tuning.string()},
                    (tuning / ("tune_" + std::string(driver) + ".log")).string(),
                    driver});
  }
  if (!jobs.empty()) {
    std::fprintf(stderr, "report: tuning curves of %zu driver(s)\n", jobs.size());
    if (RunJobs(jobs, 2, [](std::size_t, int) {}).failed > 0) {
      throw std::runtime_error("tuning failed; see " + tuning.string() + "/tune_*.log");
    }
  }
  const std::string command = python + " '" + script.string() + "' '" + o.sweep.string() + "'";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("tools/report.py failed");
  std::printf("report: %s/report.html\n", report.string().c_str());
  return 0;
}

}  // namespace

CommandRunner AddReportCommand(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report", "figures, tables and findings of a sweep (SWEEP_DIR/report/report.html)");
  cmd->add_option("sweep", options->sweep, "sweep directory")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--retune", options->retune, "recompute the tuning curves even if present");
  return [cmd, options] { return *cmd ? Report(*options) : -1; };
}

}  // namespace teleopsim::app
