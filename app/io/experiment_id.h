#pragma once
// What makes two runs the same experiment: the binary's version and revision, every key's value
// and the content of every file a key names (track, vehicle, gains, delay traces). Paths do not
// count, only what they hold, so a moved checkout or sweep directory is still the same experiment
// (a pipe or FIFO, which only the run may read, counts by its name).

#include <string>

#include "app/config/config.h"

namespace teleopsim::app {

// The SHA-256 of that description (docs/design.md section 8.4). Throws std::runtime_error naming
// a file a key names that cannot be read.
std::string ExperimentId(const Config& config);

}  // namespace teleopsim::app
