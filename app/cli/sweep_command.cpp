#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/flag_checks.h"
#include "app/cli/process_pool.h"
#include "app/cli/progress.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/config_text.h"
#include "app/io/atomic_file.h"
#include "app/io/csv_cursor.h"
#include "app/io/experiment_id.h"
#include "app/io/run_directory.h"
#include "app/io/run_output.h"
#include "app/io/stop_signals.h"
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
  bool force = false;  // recompute cells run with other settings; remove cells outside the grid
  fs::path out;
};

struct Cell {
  ModeInfo mode;
  double speed_kmh;
  int seed;
  fs::path dir;
  double delay_scale = 1.0;       // both links' delays multiplied by this
  bool paper_grid = true;         // part of summary.csv (else only of delay_scale.csv)
  std::vector<std::string> sets;  // the cell's whole configuration beyond --config
  std::string experiment;         // ExperimentId of that configuration
};

// The keys each cell sets itself: a --set of one would relabel every cell's results.
struct GridKey {
  const char* key;
  const char* flag;
};
constexpr GridKey kGridKeys[] = {
    {"run.mode", "--modes"}, {"run.speed_kmh", "--speeds"}, {"run.seed", "--seeds"}};
constexpr GridKey kDelayStudyKeys[] = {{"delay.downlink.scale", "--delay-scale"},
                                       {"delay.uplink.scale", "--delay-scale"}};

// Refuses a --set of a key the grid owns, naming the flag to use instead.
void RefuseGridKeys(const std::vector<std::string>& sets, bool delay_study) {
  for (const std::string& set : sets) {
    const std::string key(config_text::Trim(std::string_view(set).substr(0, set.find('='))));
    auto refuse = [&](const GridKey& g) {
      if (key == g.key) {
        throw std::runtime_error("--set " + set + ": a sweep sets '" + g.key +
                                 "' in every cell; use " + g.flag + " instead");
      }
    };
    for (const GridKey& g : kGridKeys)
      refuse(g);
    if (delay_study) {
      for (const GridKey& g : kDelayStudyKeys)
        refuse(g);
    }
  }
}

// shortest text that reads back as the same double
std::string Exact(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, end);
}

// the assignments that scale both links; 0 removes the delays altogether
std::vector<std::string> DelayScaleSets(double scale) {
  if (scale == 0.0) {
    return {"delay.downlink.kind=constant", "delay.downlink.constant_s=0",
            "delay.uplink.kind=constant", "delay.uplink.constant_s=0"};
  }
  const std::string v = std::to_string(scale);
  return {"delay.downlink.scale=" + v, "delay.uplink.scale=" + v};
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

// one row per mode x speed x seed x region (and `lap`), docs/design.md section 8.5; with the
// delay scale after the seed for the delay study. Every cell must be complete.
std::string SummaryCsv(const std::vector<Cell>& cells, bool delay_study) {
  std::string csv = delay_study ? "mode,speed_kmh,seed,delay_scale,region,rms_cte_m,max_cte_m,"
                                  "time_s,mean_speed_mps,reset\n"
                                : "mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,"
                                  "mean_speed_mps,reset\n";
  for (const Cell& c : cells) {
    if (!delay_study && !c.paper_grid)
      continue;
    const fs::path file = c.dir / "summary.json";
    nlohmann::json summary;
    try {
      summary = nlohmann::json::parse(ReadText(file, "run summary"));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(file.string() + ": " + e.what());
    }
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

std::vector<Cell> BuildCells(const SweepOptions& o, const std::vector<ModeInfo>& modes) {
  std::vector<Cell> cells;
  const double max_speed = *std::max_element(o.speeds_kmh.begin(), o.speeds_kmh.end());
  auto add = [&](const ModeInfo& m, double v, int seed, const std::string& name, double scale,
                 bool paper_grid) {
    Cell c{m, v, seed, o.out / "runs" / name, scale, paper_grid, {}, {}};
    c.sets = {"run.mode=" + std::string(m.name), "run.speed_kmh=" + Exact(v),
              "run.seed=" + std::to_string(seed)};
    c.sets.insert(c.sets.end(), o.config.sets.begin(), o.config.sets.end());
    if (scale != 1.0) {
      const auto scaled = DelayScaleSets(scale);
      c.sets.insert(c.sets.end(), scaled.begin(), scaled.end());
    }
    cells.push_back(std::move(c));
  };
  for (const ModeInfo& m : modes) {
    for (double v : o.speeds_kmh) {
      for (int seed = 1; seed <= o.seeds; ++seed) {
        add(m, v, seed, CellName(m, v, seed), 1.0, true);
        // the delay study runs at the highest speed only, where delays matter most
        for (double scale : o.delay_scales) {
          if (scale == 1.0 || v != max_speed)
            continue;  // the paper's grid already has it
          char suffix[32];
          std::snprintf(suffix, sizeof suffix, "_ds%g", scale);
          add(m, v, seed, CellName(m, v, seed) + suffix, scale, false);
        }
      }
    }
  }
  return cells;
}

// What a sweep finds of its cells in its directory before it runs.
struct CellSurvey {
  std::vector<std::size_t> to_run;   // absent or incomplete: run them
  std::vector<std::size_t> changed;  // complete, but another experiment
  std::vector<fs::path> strays;      // cell directories that are not in this grid
  std::size_t done = 0;              // complete, the same experiment: reused
};

// `base_file`: the sweep's resolved base configuration, as its children read it.
CellSurvey Survey(const SweepOptions& o, const fs::path& base_file, std::vector<Cell>& cells) {
  const ConfigSchema schema = BuildSchema();
  CellSurvey survey;
  RemoveAbandonedStagingIn(o.out / "runs");  // of workers killed with an earlier sweep
  std::set<std::string> names;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    Cell& c = cells[i];
    names.insert(c.dir.filename().string());
    ConfigOptions options;
    options.config_file = base_file.string();
    options.sets = c.sets;
    c.experiment = ExperimentId(options.Resolve(schema));
    if (!fs::exists(c.dir)) {
      survey.to_run.push_back(i);
      continue;
    }
    try {
      if (VerifyRunDirectory(c.dir).experiment == c.experiment)
        ++survey.done;
      else
        survey.changed.push_back(i);
    } catch (const IncompleteRun&) {
      survey.to_run.push_back(i);  // an interrupted cell: it is replaced as a whole
    }
  }
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(o.out / "runs", ec)) {
    const std::string name = entry.path().filename().string();
    if (name.front() != '.' && entry.is_directory() && !names.count(name))
      survey.strays.push_back(entry.path());
  }
  return survey;
}

// Without --force, a directory that holds other experiments is refused, before anything changes.
void RefuseOtherExperiments(const SweepOptions& o, const std::vector<Cell>& cells,
                            const CellSurvey& survey) {
  if (o.force)
    return;
  if (!survey.changed.empty()) {
    throw std::runtime_error(
        std::to_string(survey.changed.size()) + " run(s) in '" + o.out.string() +
        "' were made with other settings, inputs or another teleopsim (e.g. " +
        cells[survey.changed.front()].dir.filename().string() +
        "); resuming would mix two experiments: use --force to recompute them, or another --out");
  }
  if (!survey.strays.empty()) {
    throw std::runtime_error(
        "'" + o.out.string() + "' holds " + std::to_string(survey.strays.size()) +
        " run(s) outside this grid (e.g. " + survey.strays.front().filename().string() +
        "), which its summary.csv would not describe: run the same grid, --force to remove "
        "them, or another --out");
  }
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
  RefuseGridKeys(o.config.sets, !o.delay_scales.empty());
  // --config is read once (it may be a pipe); every cell is resolved from this base, as its
  // child process resolves it from OUT/config.resolved.toml
  const Config base = o.config.Resolve(BuildSchema());
  const TemporaryFile base_file("sweep-base", ".toml", base.ToToml());
  std::vector<Cell> cells = BuildCells(o, modes);
  const CellSurvey survey = Survey(o, base_file.path(), cells);
  RefuseOtherExperiments(o, cells, survey);

  RequireWritableDirectory(o.out);
  // the summaries describe the grid once every cell is complete, and are absent until then
  for (const char* name : {"summary.csv", "delay_scale.csv"})
    fs::remove(o.out / name);
  WriteResolvedConfig(base, o.out);
  for (const fs::path& stray : survey.strays)
    fs::remove_all(stray);
  std::vector<std::size_t> to_run = survey.to_run;
  to_run.insert(to_run.end(), survey.changed.begin(), survey.changed.end());
  std::sort(to_run.begin(), to_run.end());

  std::vector<Job> jobs;
  fs::create_directories(o.out / "logs");
  for (const std::size_t i : to_run) {
    const Cell& c = cells[i];
    Job job;
    job.args = {"run", "--config", (o.out / "config.resolved.toml").string()};
    for (const std::string& set : c.sets)
      job.args.insert(job.args.end(), {"--set", set});
    job.args.insert(job.args.end(), {"--out", c.dir.string()});
    job.label = c.dir.filename().string();
    job.log_file = (o.out / "logs" / (job.label + ".log")).string();
    jobs.push_back(job);
  }
  std::fprintf(stderr, "sweep: %zu runs, %zu done before, %zu recomputed, %d worker process(es)\n",
               cells.size(), survey.done, survey.changed.size(), workers);
  const StopSignals stop_signals(/*restart_calls=*/false);
  Progress progress("sweep", jobs.size());
  const JobsOutcome outcome = RunJobs(jobs, workers, [&](std::size_t j, int code) {
    progress.Step(jobs[j].label + (code == 0 ? "" : " FAILED (see " + jobs[j].log_file + ")"));
  });
  progress.Finish();
  if (outcome.stop_signal != 0) {
    std::fprintf(
        stderr,
        "teleopsim: sweep interrupted by %s: %d run(s) unfinished, %d failed; summary.csv not "
        "written; the same command resumes it\n",
        StopSignals::Name(outcome.stop_signal).c_str(), outcome.unfinished, outcome.failed);
    return StopSignals::ExitCode(outcome.stop_signal);
  }
  if (outcome.failed > 0) {
    std::fprintf(stderr,
                 "teleopsim: error: %d of %zu run(s) failed (their logs in %s); summary.csv not "
                 "written; the same command retries them\n",
                 outcome.failed, jobs.size(), (o.out / "logs").c_str());
    return 1;
  }
  for (const Cell& c : cells) {
    if (VerifyRunDirectory(c.dir).experiment != c.experiment)
      throw std::runtime_error(c.dir.string() + ": not the run this sweep asked for");
  }
  WriteFileAtomic(o.out / "summary.csv", SummaryCsv(cells, false));
  if (!o.delay_scales.empty()) {
    WriteFileAtomic(o.out / "delay_scale.csv", SummaryCsv(cells, true));
  }
  std::printf("wrote %s/summary.csv (%zu runs)\n", o.out.string().c_str(), cells.size());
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
  cmd->add_flag("--force", options->force,
                "recompute runs made with other settings, inputs or teleopsim; remove runs "
                "outside this grid");
  options->config.AddTo(*cmd);
  cmd->add_option("--out", options->out, "sweep directory")->required();
  return [cmd, options] { return *cmd ? Sweep(*options) : -1; };
}

}  // namespace teleopsim::app
