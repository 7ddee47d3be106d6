#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "physics/vehicle_params.h"

namespace teleopsim::app {

// Adds "vehicle.file" (the vehicle file, assets/vehicles/*.toml, default the paper's sedan) and
// one key "vehicle.<path>" per field of physics::VehicleParams, e.g. "vehicle.mass_kg",
// "vehicle.front.spring_rate_npm", "vehicle.aero.c_side", with the defaults of VehicleParams{}.
void AddVehicleKeys(ConfigSchema& schema);

// The vehicle.* keys as VehicleParams. Throws ConfigError naming the keys on a coefficient table
// whose length is not AeroParams::kTable, and on parameters that contradict each other: axle
// masses that do not sum to the mass (0.1 %) or do not match the CG position (0.5 %), unsprung
// masses that leave no sprung mass on an axle or exceed the yaw inertia, aero angles that do not
// increase.
physics::VehicleParams VehicleParamsFrom(const Config& config);

// Resolves in the order: schema defaults, the vehicle file (keys relative to "vehicle."), the
// scenario file, then `sets`. The vehicle file is the value of vehicle.file after a first pass over
// the scenario file and `sets`, so either may choose the car and override single keys of it; an
// empty vehicle.file reads no vehicle file.
Config ResolveWithVehicle(const ConfigSchema& schema,
                          const std::optional<std::filesystem::path>& scenario,
                          const std::vector<std::string>& sets);

}  // namespace teleopsim::app
