#pragma once

#include "app/config.h"
#include "app/config_schema.h"
#include "app/maneuver.h"

namespace teleopsim::app {

// plant.dt_s and the maneuver.* keys, with the defaults of ManeuverSettings{}.
void AddManeuverKeys(ConfigSchema& schema);
ManeuverSettings ManeuverSettingsFrom(const Config& config);

}  // namespace teleopsim::app
