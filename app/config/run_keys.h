#pragma once

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "app/sim/run_settings.h"

namespace teleopsim::app {

// run.*, operator.*, record.*, delay.*, driver.*, smith.*, speed_controller.* and reset.* keys,
// with the defaults of RunSettings{}.
void AddRunKeys(ConfigSchema& schema);
RunSettings RunSettingsFrom(const Config& config);

}  // namespace teleopsim::app
