#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "app/config/config.h"
#include "app/config/vehicle_keys.h"

namespace teleopsim::app {

// Options every simulation command shares: the scenario file and its overrides. Command flags
// such as --mode or --track are turned into --set assignments placed before the user's own, so
// an explicit --set still wins.
struct ConfigOptions {
  std::string config_file;
  std::vector<std::string> sets;

  void AddTo(CLI::App& command) {
    command.add_option("--config", config_file, "scenario file (assets/scenarios/*.toml)")
        ->check(CLI::ExistingFile);
    command
        .add_option("--set", sets, "override one key, key=value (repeatable; see config --list)")
        ->take_all();
  }

  Config Resolve(const ConfigSchema& schema, const std::vector<std::string>& flag_sets = {}) const {
    std::optional<std::filesystem::path> file;
    if (!config_file.empty())
      file = config_file;
    std::vector<std::string> all = flag_sets;
    all.insert(all.end(), sets.begin(), sets.end());
    return ResolveWithVehicle(schema, file, all);
  }

  // the same options as arguments for a child `teleopsim` process
  std::vector<std::string> AsArguments() const {
    std::vector<std::string> args;
    if (!config_file.empty())
      args.insert(args.end(), {"--config", config_file});
    for (const std::string& s : sets)
      args.insert(args.end(), {"--set", s});
    return args;
  }
};

}  // namespace teleopsim::app
