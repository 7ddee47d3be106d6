#include "app/config/run_setup.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "control/delay_model.h"

namespace teleopsim::app {

RunSetup PrepareRun(const Config& config) {
  RunSettings settings = RunSettingsFrom(config);
  // a delay model the keys' ranges allow but the model cannot sample fails here, not mid-run
  for (const auto& [link, delays] : {std::pair{"delay.downlink", &settings.downlink},
                                     std::pair{"delay.uplink", &settings.uplink}}) {
    try {
      control::DelayModel(*delays, 0);
    } catch (const std::exception& e) {
      throw std::runtime_error(std::string("keys '") + link + ".*': " + e.what());
    }
  }
  physics::VehicleParams vehicle = VehicleParamsFrom(config);
  physics::Track track =
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m"));
  return {std::move(settings), std::move(vehicle), std::move(track)};
}

}  // namespace teleopsim::app
