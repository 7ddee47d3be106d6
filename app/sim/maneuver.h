#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "physics/vehicle_params.h"

namespace teleopsim::app {

// Settings of the validation maneuvers (the maneuver.* and plant.* configuration keys).
struct ManeuverSettings {
  double dt = 1e-3;                                     // plant step, s
  std::vector<double> mu_list = {1.0, 0.7, 0.5, 0.33};  // road mu of launch and brake
  double circle_speed_kmh = 50.0;                       // steady-circle speed
  double step_steer_speed_kmh = 80.0;                   // step-steer speed (ISO 7401)
  double step_steer_ay = 4.0;     // steady lateral acceleration aimed at, m/s^2
  double gust_speed_kmh = 100.0;  // gust run speed
  double gust_peak_mps = 20.0;    // crosswind peak
  double gust_length_m = 30.0;    // Chinese-hat decay length
  double slope_grade = 0.10;      // slope-hold grade, rise/run
};

struct ManeuverOutput {
  std::string timeseries_csv;      // 100 Hz, its own columns (maneuver.cpp kHeader), then `case`
  nlohmann::ordered_json summary;  // the maneuver's figures
};

// static, launch, brake, steady-circle, step-steer, gust, slope-hold, actuator-step
const std::vector<std::string>& ManeuverNames();

// Runs one maneuver with the car of `params`. Throws std::invalid_argument for an unknown name.
ManeuverOutput RunManeuver(const std::string& name, const physics::VehicleParams& params,
                           const ManeuverSettings& settings);

}  // namespace teleopsim::app
