#pragma once

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "app/sim/maneuver.h"

namespace teleopsim::app {

// plant.dt_s and the maneuver.* keys, with the defaults of ManeuverSettings{}.
void AddManeuverKeys(ConfigSchema& schema);
ManeuverSettings ManeuverSettingsFrom(const Config& config);

}  // namespace teleopsim::app
