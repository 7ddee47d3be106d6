#pragma once

#include "app/config/config.h"
#include "app/sim/run_settings.h"
#include "physics/track.h"
#include "physics/vehicle_params.h"

namespace teleopsim::app {

// Everything one run needs, read from a resolved configuration and checked before any work
// starts: the settings, the car, the track, and delay models that can actually be sampled.
struct RunSetup {
  RunSettings settings;
  physics::VehicleParams vehicle;
  physics::Track track;
};

// Throws std::runtime_error naming the file or key of the first problem.
RunSetup PrepareRun(const Config& config);

}  // namespace teleopsim::app
