#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"
#include "app/config/maneuver_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/atomic_file.h"
#include "app/io/run_output.h"
#include "app/sim/maneuver.h"

namespace teleopsim::app {
namespace {

struct ManeuverOptions {
  ConfigOptions config;  // with --vehicle
  std::string name;
  std::filesystem::path out;
};

// `teleopsim maneuver NAME`: one vehicle validation maneuver.
int Maneuver(const ManeuverOptions& o) {
  const Config config = o.config.Resolve(BuildSchema());
  const physics::VehicleParams vehicle = VehicleParamsFrom(config);
  const ManeuverOutput result = RunManeuver(o.name, vehicle, ManeuverSettingsFrom(config));
  WriteFileAtomic(o.out / "timeseries.csv", result.timeseries_csv);
  WriteFileAtomic(o.out / "summary.json", result.summary.dump(2) + "\n");
  WriteResolvedConfig(config, o.out);
  std::printf("%s\n", result.summary["result"].dump(2).c_str());
  std::printf("wrote %s/{timeseries.csv,summary.json,config.resolved.toml}\n",
              o.out.string().c_str());
  return 0;
}

}  // namespace

CommandRunner AddManeuverCommand(CLI::App& app) {
  auto options = std::make_shared<ManeuverOptions>();
  CLI::App* cmd = app.add_subcommand("maneuver", "run a vehicle validation maneuver");
  cmd->add_option("name", options->name, "maneuver")
      ->required()
      ->check(CLI::IsMember(ManeuverNames()));
  options->config.AddTo(*cmd);
  options->config.AddKeyFlag(*cmd, "--vehicle", "vehicle.file",
                             "vehicle file (same as --set vehicle.file=FILE)");
  cmd->add_option("--out", options->out, "output directory")->required();
  return [cmd, options] { return *cmd ? Maneuver(*options) : -1; };
}

}  // namespace teleopsim::app
