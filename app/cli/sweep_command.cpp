#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/flag_checks.h"
#include "app/cli/process_pool.h"
#include "app/cli/progress.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/io/atomic_file.h"
#include "app/io/run_output.h"
#include "app/sim/run_settings.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  ConfigOptions config;
  std::string modes = "all";
  std::vector<double> speeds_kmh = {14, 16, 18, 20, 22, 24, 26};
  int seeds = 1;
  std::vector<double> delay_scales;  // empty: the paper's delays only
  int jobs = CoreCount();
  fs::path out;
};

struct Cell {
  ModeInfo mode;
  double speed_kmh;
  int seed;
  fs::path dir;
  double delay_scale = 1.0;  // both links' delays multiplied by this
  bool paper_grid = true;    // part of summary.csv (else only of delay_scale.csv)
};

// the --set assignments that scale both links; 0 removes the delays altogether
std::vector<std::string> DelayScaleArguments(double scale) {
  if (scale == 0.0) {
    return {"--set", "delay.downlink.kind=constant", "--set", "delay.downlink.constant_s=0",
            "--set", "delay.uplink.kind=constant",   "--set", "delay.uplink.constant_s=0"};
  }
  const std::string v = std::to_string(scale);
  return {"--set", "delay.downlink.scale=" + v, "--set", "delay.uplink.scale=" + v};
}

std::vector<ModeInfo> ParseModes(const std::string& list) {
  std::vector<ModeInfo> modes;
  if (list == "all") {
    for (const ModeInfo& m : Modes()) {
      if (!m.human)
        modes.push_back(m);
    }
    return modes;
  }
  std::stringstream in(list);
  std::string name;
  while (std::getline(in, name, ',')) {
    const auto mode = FindMode(name);
    if (!mode) {
      throw std::runtime_error("--modes: unknown mode '" + name + "' (one of " + ModeNames() +
                               ", or all)");
    }
    if (mode->human)
      throw std::runtime_error("--modes: mode '" + name + "' needs a person (teleopsim-gui)");
    modes.push_back(*mode);
  }
  if (modes.empty())
    throw std::runtime_error("--modes: no mode given");
  return modes;
}

std::string CellName(const ModeInfo& mode, double speed_kmh, int seed) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "%s_%gkmh_seed%d", mode.name, speed_kmh, seed);
  return buffer;
}

std::string Read(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// one row per mode x speed x seed x region (and `lap`), docs/design.md section 8.5; with the
// delay scale after the seed for the delay study
std::string SummaryCsv(const std::vector<Cell>& cells, bool delay_study) {
  std::string csv = delay_study ? "mode,speed_kmh,seed,delay_scale,region,rms_cte_m,max_cte_m,"
                                  "time_s,mean_speed_mps,reset\n"
                                : "mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,"
                                  "mean_speed_mps,reset\n";
  for (const Cell& c : cells) {
    if (!delay_study && !c.paper_grid)
      continue;
    const fs::path file = c.dir / "summary.json";
    if (!fs::exists(file))
      continue;
    const auto summary = nlohmann::json::parse(Read(file));
    auto row = [&](const nlohmann::json& m) {
      char scale[32] = "";
      if (delay_study)
        std::snprintf(scale, sizeof scale, "%g,", c.delay_scale);
      char line[256];
      std::snprintf(line, sizeof line, "%s,%g,%d,%s%s,%.6f,%.6f,%.4f,%.5f,%d\n", c.mode.name,
                    c.speed_kmh, c.seed, scale, m["region"].get<std::string>().c_str(),
                    m["rms_cte_m"].get<double>(), m["max_cte_m"].get<double>(),
                    m["time_s"].get<double>(), m["mean_speed_mps"].get<double>(),
                    m["reset"].get<bool>() ? 1 : 0);
      csv += line;
    };
    for (const auto& region : summary["regions"])
      row(region);
    row(summary["lap"]);
  }
  return csv;
}

int Sweep(const SweepOptions& o) {
  // everything is checked before any work starts
  const std::vector<ModeInfo> modes = ParseModes(o.modes);
  CheckSpeeds(BuildSchema(), "--speeds", o.speeds_kmh);
  if (o.seeds < 1)
    throw std::runtime_error("--seeds must be >= 1");
  CheckRunCount("--modes x --speeds x --seeds",
                modes.size() * o.speeds_kmh.size() * static_cast<std::size_t>(o.seeds));
  const int workers = WorkerCount(o.jobs);
  for (double scale : o.delay_scales) {
    if (!(scale >= 0.0 && scale <= 10.0)) {
      throw std::runtime_error("--delay-scale: each must be in [0, 10]");
    }
  }
  const Config base = o.config.Resolve(BuildSchema());
  RequireWritableDirectory(o.out);
  WriteResolvedConfig(base, o.out);

  std::vector<Cell> cells;
  const double max_speed = *std::max_element(o.speeds_kmh.begin(), o.speeds_kmh.end());
  for (const ModeInfo& m : modes) {
    for (double v : o.speeds_kmh) {
      for (int seed = 1; seed <= o.seeds; ++seed) {
        cells.push_back({m, v, seed, o.out / "runs" / CellName(m, v, seed)});
        // the delay study runs at the highest speed only, where delays matter most
        for (double scale : o.delay_scales) {
          if (scale == 1.0 || v != max_speed)
            continue;  // the paper's grid already has it
          char suffix[32];
          std::snprintf(suffix, sizeof suffix, "_ds%g", scale);
          cells.push_back(
              {m, v, seed, o.out / "runs" / (CellName(m, v, seed) + suffix), scale, false});
        }
      }
    }
  }
  std::vector<Job> jobs;
  std::vector<std::size_t> job_cell;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const Cell& c = cells[i];
    if (fs::exists(c.dir / "summary.json"))
      continue;  // resumable: done before
    fs::create_directories(c.dir);
    Job job;
    job.args = {"run",
                "--mode",
                c.mode.name,
                "--speed",
                std::to_string(c.speed_kmh),
                "--seed",
                std::to_string(c.seed),
                "--out",
                c.dir.string()};
    // the resolved base, not --config again: a scenario on a pipe can be read only once
    job.args.insert(job.args.end(), {"--config", (o.out / "config.resolved.toml").string()});
    if (c.delay_scale != 1.0) {
      const auto scaled = DelayScaleArguments(c.delay_scale);
      job.args.insert(job.args.end(), scaled.begin(), scaled.end());
    }
    job.log_file = (c.dir / "run.log").string();
    job.label = c.dir.filename().string();
    jobs.push_back(job);
    job_cell.push_back(i);
  }
  std::fprintf(stderr, "sweep: %zu runs, %zu done before, %d worker process(es)\n", cells.size(),
               cells.size() - jobs.size(), workers);
  Progress progress("sweep", jobs.size());
  const int failed = RunJobs(jobs, workers, [&](std::size_t j, int code) {
    progress.Step(jobs[j].label + (code == 0 ? "" : " FAILED (see run.log)"));
  });
  progress.Finish();
  WriteFileAtomic(o.out / "summary.csv", SummaryCsv(cells, false));
  if (!o.delay_scales.empty()) {
    WriteFileAtomic(o.out / "delay_scale.csv", SummaryCsv(cells, true));
  }
  std::printf("wrote %s/summary.csv (%zu runs)\n", o.out.string().c_str(), cells.size());
  if (failed > 0) {
    std::fprintf(stderr, "teleopsim: error: %d run(s) failed; their run.log says why\n", failed);
    return 1;
  }
  return 0;
}

}  // namespace

CommandRunner AddSweepCommand(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand("sweep", "run a grid of modes x speeds x seeds in parallel");
  cmd->add_option("--modes", options->modes, "comma-separated modes, or all")
      ->capture_default_str();
  cmd->add_option("--speeds", options->speeds_kmh, "V_ref values, km/h")->delimiter(',');
  cmd->add_option("--seeds", options->seeds, "seeds 1..N per cell")->capture_default_str();
  cmd->add_option("--delay-scale", options->delay_scales,
                  "also run the highest speed with both links' delays scaled by each "
                  "(e.g. 0,0.5,1,1.5,2): delay_scale.csv")
      ->delimiter(',');
  cmd->add_option("--jobs", options->jobs, "worker processes")->capture_default_str();
  options->config.AddTo(*cmd);
  cmd->add_option("--out", options->out, "sweep directory")->required();
  return [cmd, options] { return *cmd ? Sweep(*options) : -1; };
}

}  // namespace teleopsim::app
