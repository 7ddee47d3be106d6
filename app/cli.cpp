#include "app/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "app/atomic_file.h"
#include "app/commands.h"
#include "app/config.h"
#include "app/config_keys.h"
#include "app/config_options.h"
#include "app/maneuver.h"
#include "app/maneuver_keys.h"
#include "app/track_report.h"
#include "app/vehicle_keys.h"
#include "app/version.h"
#include "physics/track.h"

namespace teleopsim::app {
namespace {

int RunTrack(const ConfigOptions& options, const std::string& track_file,
             const std::filesystem::path& out) {
  const ConfigSchema schema = BuildSchema();
  ConfigOptions effective = options;
  if (!track_file.empty())
    effective.sets.push_back("track.file=" + track_file);
  const Config config = effective.Resolve(schema);
  const physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  const TrackReport report = BuildTrackReport(track, SteerRateParamsFrom(config),
                                              config.GetFloatList("steer_rate.speeds_kmh"));
  WriteTrackReport(report, out);
  config.WriteResolved(out);
  std::printf("track '%s': %.3f m, %zu regions, %zu cones, %zu gusts\n", track.def().name.c_str(),
              track.length(), track.regions().size(), track.cones().size(), track.gusts().size());
  std::printf(
      "wrote %s/{centerline.csv,regions.csv,steer_rate.csv,track.json,config.resolved.toml}\n",
      out.string().c_str());
  return 0;
}

int RunManeuverCommand(const ConfigOptions& options, const std::string& name,
                       const std::string& vehicle_file, const std::filesystem::path& out) {
  const ConfigSchema schema = BuildSchema();
  ConfigOptions effective = options;
  if (!vehicle_file.empty())
    effective.sets.insert(effective.sets.begin(), "vehicle.file=" + vehicle_file);
  const Config config = effective.Resolve(schema);
  const physics::VehicleParams vehicle = VehicleParamsFrom(config);
  const ManeuverOutput result = RunManeuver(name, vehicle, ManeuverSettingsFrom(config));
  WriteFileAtomic(out / "timeseries.csv", result.timeseries_csv);
  WriteFileAtomic(out / "summary.json", result.summary.dump(2) + "\n");
  config.WriteResolved(out);
  std::printf("%s\n", result.summary["result"].dump(2).c_str());
  std::printf("wrote %s/{timeseries.csv,summary.json,config.resolved.toml}\n",
              out.string().c_str());
  return 0;
}

int RunConfig(const ConfigOptions& options, bool list) {
  const ConfigSchema schema = BuildSchema();
  if (list) {
    std::fputs(schema.FormatList().c_str(), stdout);
    return 0;
  }
  std::fputs(options.Resolve(schema).ToToml().c_str(), stdout);
  return 0;
}

}  // namespace

int RunCli(int argc, char** argv) {
  CLI::App app{"teleopsim: vehicle teleoperation under network delay (SRPT vs Smith predictor)"};
  app.set_version_flag(
      "--version", "teleopsim " + std::string(Version()) + " (" + std::string(Revision()) + ")");
  app.require_subcommand(1);

  ConfigOptions track_options;
  std::string track_file;
  std::filesystem::path track_out;
  CLI::App* track = app.add_subcommand(
      "track", "write the track report: centreline, regions, steer-rate requirement");
  track_options.AddTo(*track);
  track->add_option("--track", track_file, "track file (same as --set track.file=FILE)");
  track->add_option("--out", track_out, "output directory")->required();

  ConfigOptions maneuver_options;
  std::string maneuver_name;
  std::string vehicle_file;
  std::filesystem::path maneuver_out;
  CLI::App* maneuver = app.add_subcommand("maneuver", "run a vehicle validation maneuver");
  maneuver->add_option("name", maneuver_name, "maneuver")
      ->required()
      ->check(CLI::IsMember(ManeuverNames()));
  maneuver_options.AddTo(*maneuver);
  maneuver->add_option("--vehicle", vehicle_file, "vehicle file (same as --set vehicle.file=FILE)");
  maneuver->add_option("--out", maneuver_out, "output directory")->required();

  const std::vector<CommandRunner> runners = {AddRunCommand(app),    AddSweepCommand(app),
                                              AddTuneCommand(app),   AddReportCommand(app),
                                              AddRenderCommand(app), AddCompareCommand(app)};

  ConfigOptions config_options;
  bool list = false;
  CLI::App* config = app.add_subcommand(
      "config", "print the resolved configuration as TOML, or every key with --list");
  config_options.AddTo(*config);
  config->add_flag("--list", list, "list every key with its default, unit and allowed range");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is a usage error
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*track)
      return RunTrack(track_options, track_file, track_out);
    if (*config)
      return RunConfig(config_options, list);
    if (*maneuver) {
      return RunManeuverCommand(maneuver_options, maneuver_name, vehicle_file, maneuver_out);
    }
    for (const CommandRunner& run : runners) {
      if (const int code = run(); code >= 0)
        return code;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "teleopsim: error: %s\n", e.what());
    return 1;
  }
  return 2;
}

}  // namespace teleopsim::app
