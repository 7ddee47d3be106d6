#pragma once
// What one run's models are built from: its settings and the car's nominal parameters, read once
// when the closed loop is set up (docs/design.md sections 5 to 7).

#include <cstdint>

#include "app/sim/run_settings.h"
#include "control/delay_model.h"
#include "control/smith_predictor.h"
#include "control/srpt_controller.h"
#include "physics/vehicle_params.h"

namespace teleopsim::app {

// Independent, reproducible random streams per purpose from the run's seed (splitmix64).
std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream);

// The delay model of a link in the modes without network delay: every message at once.
control::DelayModelConfig NoDelay();

// The road wheel's travel either side of straight, rad.
double MaxRoadWheel(const physics::VehicleParams& p);

// The Smith predictor's settings with the nominal model it predicts with and the uplink delay it
// compensates.
control::SmithPredictorParams SmithParams(const RunSettings& s, const physics::VehicleParams& p);

// The SRPT controller's settings with the car's nominal geometry and actuator limits.
control::SrptControllerParams SrptParams(const RunSettings& s, const physics::VehicleParams& p);

// The lookahead or Stanley driver's gain: the override, else the mode's gains table at the run's
// speed; 0 in SRPT, which has no driver gain.
double DriverGain(const RunSettings& s);

}  // namespace teleopsim::app
