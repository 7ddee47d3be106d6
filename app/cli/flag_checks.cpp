#include "app/cli/flag_checks.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>

#include "app/config/config.h"

namespace teleopsim::app {

void CheckSpeeds(const ConfigSchema& schema, std::string_view flag,
                 const std::vector<double>& speeds_kmh) {
  if (speeds_kmh.empty())
    throw ConfigError(std::string(flag) + ": no speed given");
  for (const double v : speeds_kmh)
    FlagAssignment(schema, flag, "run.speed_kmh", FormatNumber(v));
}

int WorkerCount(int jobs) {
  if (jobs < 1)
    throw ConfigError("--jobs " + std::to_string(jobs) + ": must be at least 1");
  const int cores = CoreCount();
  if (jobs > cores) {
    std::fprintf(stderr, "teleopsim: note: --jobs %d: using %d workers, one per core\n", jobs,
                 cores);
    return cores;
  }
  return jobs;
}

void CheckRunCount(std::string_view what, std::size_t runs) {
  if (runs > kMaxSweepRuns) {
    throw ConfigError(std::string(what) + " make " + std::to_string(runs) +
                      " runs (allowed: at most " + std::to_string(kMaxSweepRuns) + ")");
  }
}

int CoreCount() {
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace teleopsim::app
