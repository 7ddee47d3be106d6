#include "app/cli/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/io/version.h"

namespace teleopsim::app {

int RunCli(int argc, char** argv) {
  CLI::App app{"teleopsim: vehicle teleoperation under network delay (SRPT vs Smith predictor)"};
  app.set_version_flag(
      "--version", "teleopsim " + std::string(Version()) + " (" + std::string(Revision()) + ")");
  app.require_subcommand(1);
  // in the order `teleopsim --help` lists them
  const std::vector<CommandRunner> runners = {
      AddTrackCommand(app),  AddManeuverCommand(app), AddRunCommand(app),
      AddSweepCommand(app),  AddTuneCommand(app),     AddReportCommand(app),
      AddRenderCommand(app), AddCompareCommand(app),  AddConfigCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version exit 0; every other parse error is a usage error
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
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
