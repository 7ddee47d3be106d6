#pragma once
// The config tests' schema (one key of every type) and their fixture: resolving a scenario file,
// layers or --set arguments in a fresh directory, and the ConfigError each gives.

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app::testing_config {

inline constexpr char kDefaultTrack[] = "/opt/teleopsim/tracks/oval.toml";

inline ConfigSchema TestSchema() {
  ConfigSchema schema;
  schema.Add({.name = "dt",
              .type = ConfigType::kFloat,
              .default_value = 0.01,
              .unit = "s",
              .min = 0.0,
              .max = 1.0,
              .min_exclusive = true,
              .help = "Physics time step"});
  schema.Add({.name = "sim.realtime",
              .type = ConfigType::kBool,
              .default_value = false,
              .help = "Pace the simulation to the wall clock"});
  schema.Add({.name = "sim.threads",
              .type = ConfigType::kInt,
              .default_value = std::int64_t{4},
              .min = 1,
              .max = 64,
              .help = "Worker threads"});
  schema.Add({.name = "steer_rate.ratio",
              .type = ConfigType::kFloat,
              .default_value = 16.0,
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true,
              .help = "Steering ratio"});
  schema.Add({.name = "steer_rate.speeds_kmh",
              .type = ConfigType::kFloatList,
              .default_value = std::vector<double>{0.0, 50.0, 100.0},
              .unit = "km/h",
              .min = 0.0,
              .max = 300.0,
              .help = "Speeds of the steer-rate table"});
  schema.Add({.name = "track.file",
              .type = ConfigType::kPath,
              .default_value = std::string(kDefaultTrack),
              .help = "Track description"});
  schema.Add({.name = "vehicle.mass",
              .type = ConfigType::kFloat,
              .default_value = 1500.0,
              .unit = "kg",
              .min = 100.0,
              .max = 10000.0,
              .help = "Curb mass"});
  schema.Add({.name = "controller.mode",
              .type = ConfigType::kEnum,
              .default_value = std::string("pid"),
              .choices = {"pid", "mpc", "manual"},
              .help = "Lateral controller"});
  schema.Add({.name = "run.label",
              .type = ConfigType::kString,
              .default_value = std::string("baseline"),
              .help = "Free-form run label"});
  return schema;
}

class ConfigTest : public testing_files::TempDirTest {
 protected:
  Config ResolveFile(const std::string& content, const std::vector<std::string>& sets = {}) {
    return Config::Resolve(schema_, WriteFile("scenario.toml", content), sets);
  }

  // The ConfigError message of resolving `content` (and `sets`); fails the test if none.
  std::string FileError(const std::string& content, const std::vector<std::string>& sets = {}) {
    SCOPED_TRACE("scenario file:\n" + content);
    return LayerError({{WriteFile("scenario.toml", content), ""}}, sets);
  }

  std::string SetError(const std::vector<std::string>& sets) {
    try {
      Config::Resolve(schema_, std::nullopt, sets);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError for --set " << sets.front();
    return "";
  }

  // The ConfigError message of resolving `layers` and `sets`; fails the test if none.
  std::string LayerError(const std::vector<ConfigLayer>& layers,
                         const std::vector<std::string>& sets = {}) {
    try {
      Config::Resolve(schema_, layers, sets);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError";
    return "";
  }

  std::string ScenarioPath() const { return (dir_ / "scenario.toml").string(); }

  ConfigSchema schema_ = TestSchema();
};

}  // namespace teleopsim::app::testing_config
