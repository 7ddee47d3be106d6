#include <cstdio>

#include "app/cli/commands.h"
#include "app/io/atomic_file.h"
#include "app/io/run_comparison.h"

namespace teleopsim::app {

namespace {

struct CompareOptions {
  std::vector<std::filesystem::path> dirs;
  std::filesystem::path csv;
};

int Compare(const CompareOptions& o) {
  std::vector<RunSummary> runs;
  for (const std::filesystem::path& dir : o.dirs)
    runs.push_back(ReadRunSummary(dir));
  const std::string table = ComparisonTable(runs);
  const std::string csv = ComparisonCsv(runs);
  std::fputs(table.c_str(), stdout);
  if (!o.csv.empty()) {
    WriteFileAtomic(o.csv, csv);
    std::printf("wrote %s\n", o.csv.string().c_str());
  }
  return 0;
}

}  // namespace

CommandRunner AddCompareCommand(CLI::App& app) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "set finished run directories side by side: RMS cte and time per region");
  cmd->add_option("run_dirs", options->dirs, "run directories (of run, sweep or teleopsim-gui)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--csv", options->csv, "also write the figures as CSV to this file");
  return [cmd, options] { return *cmd ? Compare(*options) : -1; };
}

}  // namespace teleopsim::app
