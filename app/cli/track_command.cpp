#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/io/run_output.h"
#include "app/io/track_report.h"
#include "physics/track.h"

namespace teleopsim::app {
namespace {

struct TrackOptions {
  ConfigOptions config;  // with --track
  std::filesystem::path out;
};

// `teleopsim track`: the track report of one track file.
int Track(const TrackOptions& o) {
  const Config config = o.config.Resolve(BuildSchema());
  const physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  const TrackReport report = BuildTrackReport(track, SteerRateParamsFrom(config),
                                              config.GetFloatList("steer_rate.speeds_kmh"));
  WriteTrackReport(report, o.out);
  WriteResolvedConfig(config, o.out);
  std::printf("track '%s': %.3f m, %zu regions, %zu cones, %zu gusts\n", track.def().name.c_str(),
              track.length(), track.regions().size(), track.cones().size(), track.gusts().size());
  std::printf(
      "wrote %s/{centerline.csv,regions.csv,steer_rate.csv,track.json,config.resolved.toml}\n",
      o.out.string().c_str());
  return 0;
}

}  // namespace

CommandRunner AddTrackCommand(CLI::App& app) {
  auto options = std::make_shared<TrackOptions>();
  CLI::App* cmd = app.add_subcommand(
      "track", "write the track report: centreline, regions, steer-rate requirement");
  options->config.AddTo(*cmd);
  options->config.AddKeyFlag(*cmd, "--track", "track.file",
                             "track file (same as --set track.file=FILE)");
  cmd->add_option("--out", options->out, "output directory")->required();
  return [cmd, options] { return *cmd ? Track(*options) : -1; };
}

}  // namespace teleopsim::app
