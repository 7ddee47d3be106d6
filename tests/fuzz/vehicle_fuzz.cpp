// Fuzzes a vehicle file (assets/vehicles/*.toml) as `teleopsim run --vehicle FILE` reads it: the
// vehicle.file assignment the flag becomes, the file's keys resolved relative to "vehicle.", then
// the parameters of the car with their cross-checks (VehicleParamsFrom).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/config/config_keys.h"
#include "app/config/vehicle_keys.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace app = teleopsim::app;
  static const app::ConfigSchema schema = app::BuildSchema();
  const std::string file = teleopsim::fuzz::WriteScratch("vehicle.toml", data, size).string();
  try {
    app::VehicleParamsFrom(app::ResolveWithVehicle(schema, std::nullopt, {"vehicle.file=" + file}));
  } catch (const std::runtime_error&) {
    // ConfigError: a TOML error, an unknown key, a value out of range, contradicting parameters
  }
  return 0;
}
