#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace teleopsim::app {

// Each command registers its subcommand and returns the function that runs it once parsed.
using CommandRunner = std::function<int()>;

CommandRunner AddTrackCommand(CLI::App& app);
CommandRunner AddManeuverCommand(CLI::App& app);
CommandRunner AddRunCommand(CLI::App& app);
CommandRunner AddSweepCommand(CLI::App& app);
CommandRunner AddTuneCommand(CLI::App& app);
CommandRunner AddReportCommand(CLI::App& app);
CommandRunner AddRenderCommand(CLI::App& app);
CommandRunner AddCompareCommand(CLI::App& app);
CommandRunner AddConfigCommand(CLI::App& app);

}  // namespace teleopsim::app
