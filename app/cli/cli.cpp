#include "app/cli/cli.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <new>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/io/version.h"
#include "physics/input_file.h"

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
  } catch (const std::bad_alloc&) {
    // every input is bounded (docs/design.md section 11), so this is a limit we did not foresee
    const std::string command = app.get_subcommands().front()->get_name();
    std::fprintf(stderr, "teleopsim: error: %s: out of memory; make the inputs smaller\n",
                 command.c_str());
    return 1;
  } catch (const std::exception& e) {
    // one line, whatever bytes an input put into the message
    std::fprintf(stderr, "teleopsim: error: %s\n", physics::Printable(e.what(), 2000).c_str());
    return 1;
  }
  return 2;
}

}  // namespace teleopsim::app
