#include <cstdio>
#include <memory>

#include "app/cli/commands.h"
#include "app/config/config_keys.h"
#include "app/config/config_options.h"

namespace teleopsim::app {
namespace {

struct ConfigCommandOptions {
  ConfigOptions config;
  bool list = false;
};

// `teleopsim config`: the resolved configuration as TOML, or every key with --list.
int PrintConfig(const ConfigCommandOptions& o) {
  const ConfigSchema schema = BuildSchema();
  if (o.list) {
    std::fputs(schema.FormatList().c_str(), stdout);
    return 0;
  }
  std::fputs(o.config.Resolve(schema).ToToml().c_str(), stdout);
  return 0;
}

}  // namespace

CommandRunner AddConfigCommand(CLI::App& app) {
  auto options = std::make_shared<ConfigCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "config", "print the resolved configuration as TOML, or every key with --list");
  options->config.AddTo(*cmd);
  cmd->add_flag("--list", options->list, "list every key with its default, unit and allowed range");
  return [cmd, options] { return *cmd ? PrintConfig(*options) : -1; };
}

}  // namespace teleopsim::app
