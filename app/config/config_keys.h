#pragma once

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "physics/steer_rate.h"

namespace teleopsim::app {

// Every configuration key of teleopsim, with defaults taken from the parameter structs.
ConfigSchema BuildSchema();

// Typed views of the resolved configuration.
physics::SteerRateParams SteerRateParamsFrom(const Config& config);

}  // namespace teleopsim::app
