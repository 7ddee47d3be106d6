#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

#include "app/config/config_schema.h"

// Checks of the command flags that are not a key's own value (lists of speeds, worker counts,
// grid sizes), in the words of the key they feed where there is one. Each throws ConfigError
// naming the flag, the value and the allowed range.
namespace teleopsim::app {

// A sweep of more runs than this is a typing error, not an experiment: the paper's grid is 8 x 7,
// and 10000 runs of ~3 s each are a day on two cores.
inline constexpr std::size_t kMaxSweepRuns = 10000;

// Every value as run.speed_kmh accepts it (`flag` names the list in the message).
void CheckSpeeds(const ConfigSchema& schema, std::string_view flag,
                 const std::vector<double>& speeds_kmh);

// The workers for --jobs: at least one (else ConfigError), and capped, with a note on stderr, at
// one per core of this machine: more only slow every run down. Capped rather than refused so
// that one command line works on machines with different core counts.
int WorkerCount(int jobs);

// The number of runs a command would start, at most kMaxSweepRuns.
void CheckRunCount(std::string_view what, std::size_t runs);

// The worker count `--jobs` defaults to: the cores of this machine.
int CoreCount();

}  // namespace teleopsim::app
