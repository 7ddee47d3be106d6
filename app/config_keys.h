#pragma once

#include <filesystem>

#include "app/config.h"
#include "app/config_schema.h"
#include "physics/steer_rate.h"

namespace teleopsim::app {

// Directory of the shipped assets: $TELEOPSIM_ASSETS if set, else the source tree's assets/.
std::filesystem::path AssetDir();

// Every configuration key of teleopsim, with defaults taken from the parameter structs.
ConfigSchema BuildSchema();

// Typed views of the resolved configuration.
physics::SteerRateParams SteerRateParamsFrom(const Config& config);

}  // namespace teleopsim::app
