#include <cstdio>
#include <optional>

#include "app/cli/commands.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/run_setup.h"
#include "app/io/atomic_file.h"
#include "app/io/experiment_id.h"
#include "app/io/human_input.h"
#include "app/io/run_directory.h"
#include "app/io/run_output.h"
#include "app/io/stop_signals.h"
#include "app/sim/closed_loop.h"
#include "app/video/video_output.h"

namespace teleopsim::app {

namespace {

// Without a video, a run still stops cleanly on a stop signal: checked 10 times a simulated second.
FrameHook StopHook() {
  FrameHook hook;
  hook.rate_hz = 10.0;
  hook.on_frame = [](const FrameSample& sample) {
    if (const int signal_number = StopSignals::Received())
      throw Interrupted(sample.t, signal_number);
  };
  return hook;
}

// A --video FILE inside the run directory is written in its staging directory, which the swap
// puts in place; elsewhere it is written where it was asked.
VideoOptions InStaging(VideoOptions video, const RunDirectoryWriter& directory) {
  if (video.video && !video.video->empty()) {
    const std::filesystem::path inside = std::filesystem::absolute(*video.video)
                                             .lexically_normal()
                                             .lexically_relative(directory.dir());
    if (!inside.empty() && *inside.begin() != "..")
      video.video = directory.staging() / inside;
  }
  return video;
}

// --realtime without a value: a solve may take the NMPC's whole 50 Hz period.
constexpr const char* kDefaultRealtimeDeadline_ms = "20";

struct RunOptions {
  ConfigOptions config;  // with --mode, --speed, --seed, --track and --vehicle
  std::filesystem::path out;
  bool profile = false;
  std::filesystem::path human_input;
  std::optional<std::string> realtime_ms;  // empty: kDefaultRealtimeDeadline_ms
  VideoOptions video;
};

int Run(const RunOptions& o) {
  const ConfigSchema schema = BuildSchema();
  std::vector<std::string> flags;
  if (o.realtime_ms) {
    flags.push_back(
        FlagAssignment(schema, "--realtime", "nmpc.realtime_deadline_ms",
                       o.realtime_ms->empty() ? kDefaultRealtimeDeadline_ms : *o.realtime_ms));
  }
  // everything is checked before any work starts
  const Config config = o.config.Resolve(schema, flags);
  const RunSetup setup = PrepareRun(config);
  const RunSettings& settings = setup.settings;
  const physics::VehicleParams& vehicle = setup.vehicle;
  const physics::Track& track = setup.track;
  HumanSteer human;
  if (settings.mode.human && o.human_input.empty()) {
    throw std::runtime_error("mode '" + std::string(settings.mode.name) +
                             "' is driven by a person: use teleopsim-gui, or --human-input FILE "
                             "to replay the human_input.csv of such a run");
  }
  if (!o.human_input.empty()) {
    if (!settings.mode.human) {
      throw std::runtime_error(
          "--human-input: mode '" + std::string(settings.mode.name) +
          "' has no person in the loop (human-srpt, human-direct, human-smith)");
    }
    human = RecordedHumanInput::Read(o.human_input).AsSteer();
  }
  if (o.video.any())
    ValidateVideoOptions(o.video, o.out, settings.max_time_s);
  // an input file that cannot be read fails here, before the run
  const std::string experiment = ExperimentId(config);
  // from the staging directory's creation to the swap: a stop signal ends the run cleanly
  const StopSignals stop_signals;
  RunDirectoryWriter directory(o.out);

  std::optional<FrameWriter> frames;
  if (o.video.any()) {
    frames.emplace(InStaging(o.video, directory), directory.staging(), track, vehicle,
                   settings.mode.name);
    frames->ShowAs(o.out);
  }
  const FrameHook hook = frames ? frames->Hook() : StopHook();
  RunResult result;
  try {
    result = RunClosedLoop(track, vehicle, settings, o.profile, hook, human);
  } catch (const Interrupted& stop) {
    // no run directory: only a finished run writes one
    if (!frames) {
      std::fprintf(stderr, "teleopsim: %s at t = %.3f s (simulated); no run directory written\n",
                   stop.what(), stop.t_s());
      return StopSignals::ExitCode(stop.signal_number());
    }
    frames->ShowAs(directory.interrupted_dir());
    const int code = frames->Abandon(stop);
    directory.KeepAsInterrupted();
    std::fprintf(stderr, "  %s holds them; it is not a run directory\n",
                 directory.interrupted_dir().c_str());
    return code;
  }
  const RunOutput output = DescribeRun(result, settings, track, vehicle.name);
  WriteRunFiles(directory.staging(), output, result, config);
  std::string video_error;
  if (frames) {
    try {
      frames->Finish();
    } catch (const std::exception& e) {
      video_error = e.what();  // the results stand without their video
    }
  }
  directory.Commit(experiment);
  std::printf("%s at %g km/h, seed %llu: lap RMS cte %.3f m, max %.3f m, %d reset(s), %s\n",
              settings.mode.name, settings.speed_kmh,
              static_cast<unsigned long long>(settings.seed), result.lap.rms_cte_m,
              result.lap.max_cte_m, result.resets,
              result.finished ? "finished" : "did not reach the end");
  std::printf("%.1f s simulated in %.2f s wall (%.0fx real time)\n", result.timing.sim_s,
              result.timing.wall_s, result.timing.sim_s / std::max(result.timing.wall_s, 1e-9));
  if (o.profile) {
    for (int p = 0; p < RunTiming::kPhases; ++p) {
      std::printf("  %-20s %8.3f s\n", RunTiming::kPhaseNames[p], result.timing.phase_s[p]);
    }
  }
  std::printf("wrote %s\n", o.out.string().c_str());
  if (!video_error.empty()) {
    std::fprintf(stderr, "teleopsim: error: video: %s\n", video_error.c_str());
    return 1;
  }
  if (frames) {
    for (const std::string& line : frames->Report()) {
      std::printf("%s\n", line.c_str());
    }
  }
  return 0;
}

}  // namespace

CommandRunner AddRunCommand(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "one closed-loop run of a mode over the track");
  options->config.AddKeyFlag(*cmd, "--mode", "run.mode", "teleoperation mode: " + ModeNames());
  options->config.AddKeyFlag(*cmd, "--speed", "run.speed_kmh", "V_ref, km/h (0, 60]");
  options->config.AddKeyFlag(*cmd, "--seed", "run.seed", "seed of the network delays");
  options->config.AddTo(*cmd);
  options->config.AddKeyFlag(*cmd, "--track", "track.file",
                             "track file (same as --set track.file=FILE)");
  options->config.AddKeyFlag(*cmd, "--vehicle", "vehicle.file",
                             "vehicle file (--set vehicle.file=FILE)");
  cmd->add_option("--out", options->out, "run directory")->required();
  cmd->add_option("--human-input", options->human_input,
                  "human modes: replay a recorded human_input.csv")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--profile", options->profile, "time every phase of the loop (timing.json)");
  cmd->add_option_function<std::string>(
         "--realtime", [options](const std::string& ms) { options->realtime_ms = ms; },
         "SRPT: stop each NMPC solve at this wall-clock deadline too (default 20 ms, the NMPC "
         "period; same as --set nmpc.realtime_deadline_ms=MS); results then depend on the machine")
      ->expected(0, 1)
      ->type_name("[MS]");
  AddVideoOptions(*cmd, &options->video);
  return [cmd, options] { return *cmd ? Run(*options) : -1; };
}

}  // namespace teleopsim::app
