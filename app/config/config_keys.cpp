#include "app/config/config_keys.h"

#include "app/config/data_dir.h"
#include "app/config/maneuver_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"

namespace teleopsim::app {

ConfigSchema BuildSchema() {
  ConfigSchema schema;
  schema.Add({.name = "track.file",
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "tracks/paper.toml").string(),
              .required = true,
              .help = "track file (assets/tracks/*.toml)"});
  schema.Add({.name = "track.sample_spacing_m",
              .type = ConfigType::kFloat,
              .default_value = 0.1,
              .unit = "m",
              .min = 0.005,
              .max = 0.1,
              .help = "largest distance between centreline samples"});
  schema.Add({.name = "steer_rate.speeds_kmh",
              .type = ConfigType::kFloatList,
              .default_value = std::vector<double>{14, 16, 18, 20, 22, 24, 26},
              .unit = "km/h",
              .min = 0.0,
              .max = 200.0,
              .min_exclusive = true,
              .help = "speeds of the steer-rate requirement table"});
  AddVehicleKeys(schema);
  AddManeuverKeys(schema);
  AddRunKeys(schema);
  return schema;
}

physics::SteerRateParams SteerRateParamsFrom(const Config& config) {
  // the paper's estimate uses the car's own wheelbase, ratio and actuator limit
  physics::SteerRateParams p;
  p.wheelbase_m =
      config.GetFloat("vehicle.cg_to_front_m") + config.GetFloat("vehicle.cg_to_rear_m");
  p.steer_ratio = config.GetFloat("vehicle.steering.ratio");
  p.limit_dps = config.GetFloat("vehicle.steering.rate_limit_dps");
  return p;
}

}  // namespace teleopsim::app
