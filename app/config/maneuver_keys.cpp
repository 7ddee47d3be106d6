#include "app/config/maneuver_keys.h"

#include "app/config/float_keys.h"

namespace teleopsim::app {
namespace {

const std::initializer_list<FloatKey<ManeuverSettings>> kFloatKeys = {
    {"maneuver.circle_speed_kmh", &ManeuverSettings::circle_speed_kmh, "km/h", 10.0, 150.0, false,
     "steady-circle speed (ISO 4138 constant-speed method)"},
    {"maneuver.step_steer_speed_kmh", &ManeuverSettings::step_steer_speed_kmh, "km/h", 10.0, 200.0,
     false, "step-steer speed (ISO 7401)"},
    {"maneuver.step_steer_ay_mps2", &ManeuverSettings::step_steer_ay, "m/s^2", 0.5, 8.0, false,
     "steady lateral acceleration the step-steer angle aims at"},
    {"maneuver.gust_speed_kmh", &ManeuverSettings::gust_speed_kmh, "km/h", 5.0, 200.0, false,
     "speed of the straight gust run"},
    {"maneuver.gust_peak_mps", &ManeuverSettings::gust_peak_mps, "m/s", 0.0, 60.0, false,
     "crosswind peak of the gust run"},
    {"maneuver.gust_length_m", &ManeuverSettings::gust_length_m, "m", 1.0, 200.0, false,
     "decay length of the gust run's Chinese hat"},
    {"maneuver.slope_grade", &ManeuverSettings::slope_grade, "", 0.0, 0.5, false,
     "slope-hold grade, rise over run"},
};

}  // namespace

void AddManeuverKeys(ConfigSchema& schema) {
  const ManeuverSettings defaults;
  schema.Add({.name = "plant.dt_s",
              .type = ConfigType::kFloat,
              .default_value = defaults.dt,
              .unit = "s",
              .min = 1e-4,
              .max = 2e-3,
              .help = "plant (Bullet) step; 1e-3 is the paper's 1000 Hz"});
  schema.Add({.name = "maneuver.mu_list",
              .type = ConfigType::kFloatList,
              .default_value = defaults.mu_list,
              .min = 0.0,
              .max = 1.5,
              .min_exclusive = true,
              .help = "road mu of each launch and brake case"});
  AddFloatKeys(schema, "", defaults, kFloatKeys);
}

ManeuverSettings ManeuverSettingsFrom(const Config& config) {
  ManeuverSettings m;
  m.dt = config.GetFloat("plant.dt_s");
  m.mu_list = config.GetFloatList("maneuver.mu_list");
  ReadFloatKeys(config, "", &m, kFloatKeys);
  return m;
}

}  // namespace teleopsim::app
