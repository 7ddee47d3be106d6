#pragma once

#include <CLI/CLI.hpp>
#include <list>
#include <optional>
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

  // A flag that sets one key (--speed: run.speed_kmh). Its text is kept as typed, so there is no
  // "unset" value a user could type by accident, and Resolve checks it as the key's --set would
  // (FlagAssignment), with the key's range in a message that names the flag.
  void AddKeyFlag(CLI::App& command, const std::string& flag, const std::string& key,
                  const std::string& help) {
    KeyFlag* f = &key_flags_.emplace_back(KeyFlag{flag, key, std::nullopt});
    command.add_option_function<std::string>(
        flag, [f](const std::string& text) { f->value = text; }, help);
  }

  // Resolves the layers with, in order, the key flags given, `flag_sets` and the user's --set.
  Config Resolve(const ConfigSchema& schema, const std::vector<std::string>& flag_sets = {}) const {
    std::optional<std::filesystem::path> file;
    if (!config_file.empty())
      file = config_file;
    std::vector<std::string> all;
    for (const KeyFlag& f : key_flags_) {
      if (f.value)
        all.push_back(FlagAssignment(schema, f.flag, f.key, *f.value));
    }
    all.insert(all.end(), flag_sets.begin(), flag_sets.end());
    all.insert(all.end(), sets.begin(), sets.end());
    return ResolveWithVehicle(schema, file, all);
  }

 private:
  struct KeyFlag {
    std::string flag;
    std::string key;
    std::optional<std::string> value;  // as typed; unset when the flag was not given
  };
  std::list<KeyFlag> key_flags_;  // a list: the parser's callbacks hold pointers into it
};

}  // namespace teleopsim::app
