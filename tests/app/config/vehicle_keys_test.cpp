#include "app/config/vehicle_keys.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "app/config/config.h"
#include "app/config/config_keys.h"
#include "app/config/data_dir.h"
#include "physics/vehicle_params.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using physics::VehicleParams;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

// Every field of VehicleParams by its key name relative to "vehicle.", with whether `a` and `b`
// agree on it. Written out here, independently of vehicle_keys.cpp, so that a field without a key
// (or a key bound to the wrong field) shows up.
std::vector<std::pair<std::string, bool>> CompareFields(const VehicleParams& a,
                                                        const VehicleParams& b) {
  std::vector<std::pair<std::string, bool>> fields;
#define TELEOPSIM_FIELD(path) fields.emplace_back(#path, a.path == b.path)
#define TELEOPSIM_AXLE(axle)                  \
  TELEOPSIM_FIELD(axle.spring_rate_npm);      \
  TELEOPSIM_FIELD(axle.damping_bump_nspm);    \
  TELEOPSIM_FIELD(axle.damping_rebound_nspm); \
  TELEOPSIM_FIELD(axle.anti_roll_nm_per_rad); \
  TELEOPSIM_FIELD(axle.bump_travel_m);        \
  TELEOPSIM_FIELD(axle.rebound_travel_m);     \
  TELEOPSIM_FIELD(axle.stop_rate_npm);        \
  TELEOPSIM_FIELD(axle.track_m);              \
  TELEOPSIM_FIELD(axle.unsprung_mass_kg);     \
  TELEOPSIM_FIELD(axle.wheel_inertia_kgm2)
  TELEOPSIM_FIELD(name);
  TELEOPSIM_FIELD(mass_kg);
  TELEOPSIM_FIELD(yaw_inertia_kgm2);
  TELEOPSIM_FIELD(front_axle_mass_kg);
  TELEOPSIM_FIELD(rear_axle_mass_kg);
  TELEOPSIM_FIELD(cg_to_front_m);
  TELEOPSIM_FIELD(cg_to_rear_m);
  TELEOPSIM_FIELD(cg_height_m);
  TELEOPSIM_FIELD(sprung_roll_inertia_kgm2);
  TELEOPSIM_FIELD(sprung_pitch_inertia_kgm2);
  TELEOPSIM_AXLE(front);
  TELEOPSIM_AXLE(rear);
  TELEOPSIM_FIELD(steering.ratio);
  TELEOPSIM_FIELD(steering.rate_limit_dps);
  TELEOPSIM_FIELD(steering.max_road_wheel_deg);
  TELEOPSIM_FIELD(steering.ackermann);
  TELEOPSIM_FIELD(steering.compliance_rad_per_n);
  TELEOPSIM_FIELD(powertrain.max_drive_torque_nm);
  TELEOPSIM_FIELD(powertrain.max_power_w);
  TELEOPSIM_FIELD(powertrain.max_brake_front_nm);
  TELEOPSIM_FIELD(powertrain.max_brake_rear_nm);
  TELEOPSIM_FIELD(powertrain.brake_balance_front);
  TELEOPSIM_FIELD(powertrain.rolling_resistance);
  TELEOPSIM_FIELD(powertrain.max_accel_mps2);
  TELEOPSIM_FIELD(powertrain.max_decel_mps2);
  TELEOPSIM_FIELD(powertrain.traction_control);
  TELEOPSIM_FIELD(powertrain.abs);
  TELEOPSIM_FIELD(powertrain.slip_target);
  TELEOPSIM_FIELD(tyre.fnomin_n);
  TELEOPSIM_FIELD(tyre.lfzo);
  TELEOPSIM_FIELD(tyre.r0_m);
  TELEOPSIM_FIELD(tyre.vertical_stiffness_npm);
  TELEOPSIM_FIELD(tyre.vertical_damping_nspm);
  TELEOPSIM_FIELD(tyre.pcx1);
  TELEOPSIM_FIELD(tyre.pdx1);
  TELEOPSIM_FIELD(tyre.pdx2);
  TELEOPSIM_FIELD(tyre.pex1);
  TELEOPSIM_FIELD(tyre.pex2);
  TELEOPSIM_FIELD(tyre.pex3);
  TELEOPSIM_FIELD(tyre.pkx1);
  TELEOPSIM_FIELD(tyre.pkx2);
  TELEOPSIM_FIELD(tyre.pkx3);
  TELEOPSIM_FIELD(tyre.pcy1);
  TELEOPSIM_FIELD(tyre.pdy1);
  TELEOPSIM_FIELD(tyre.pdy2);
  TELEOPSIM_FIELD(tyre.pey1);
  TELEOPSIM_FIELD(tyre.pey2);
  TELEOPSIM_FIELD(tyre.pky1);
  TELEOPSIM_FIELD(tyre.pky2);
  TELEOPSIM_FIELD(tyre.pty1);
  TELEOPSIM_FIELD(tyre.pty2);
  TELEOPSIM_FIELD(tyre.sigma_k_m);
  TELEOPSIM_FIELD(tyre.v_low_mps);
  TELEOPSIM_FIELD(tyre.low_speed_damping_ratio);
  TELEOPSIM_FIELD(tyre.airborne_relaxation_s);
  TELEOPSIM_FIELD(aero.frontal_area_m2);
  TELEOPSIM_FIELD(aero.ref_length_m);
  TELEOPSIM_FIELD(aero.air_density);
  TELEOPSIM_FIELD(aero.angle_deg);
  TELEOPSIM_FIELD(aero.c_drag);
  TELEOPSIM_FIELD(aero.c_side);
  TELEOPSIM_FIELD(aero.c_yaw);
  TELEOPSIM_FIELD(aero.c_roll);
#undef TELEOPSIM_AXLE
#undef TELEOPSIM_FIELD
  return fields;
}

// Full key names ("vehicle.<path>") of the fields where `a` and `b` differ.
std::vector<std::string> DifferingKeys(const VehicleParams& a, const VehicleParams& b) {
  std::vector<std::string> keys;
  for (const auto& [name, same] : CompareFields(a, b)) {
    if (!same) {
      keys.push_back("vehicle." + name);
    }
  }
  return keys;
}

// Every vehicle key that maps to a field, i.e. all but vehicle.file.
std::vector<const ConfigKey*> FieldKeys(const ConfigSchema& schema) {
  std::vector<const ConfigKey*> keys;
  for (const auto& key : schema.keys()) {
    if (key.name.rfind("vehicle.", 0) == 0 && key.name != "vehicle.file") {
      keys.push_back(&key);
    }
  }
  return keys;
}

// A valid value of `key` close to its default but different from it, as --set text. Close, so
// that the cross-field checks (0.1 % and 0.5 %) still pass.
std::string Perturbed(const ConfigKey& key) {
  auto nudge = [&](double x) {
    const double step = x == 0.0 ? 1e-4 : 1e-4 * std::abs(x);
    return x + step <= key.max ? x + step : x - step;
  };
  switch (key.type) {
    case ConfigType::kBool:
      return std::get<bool>(key.default_value) ? "false" : "true";
    case ConfigType::kFloat:
      return FormatNumber(nudge(std::get<double>(key.default_value)));
    case ConfigType::kFloatList: {
      auto list = std::get<std::vector<double>>(key.default_value);
      list.at(1) = nudge(list.at(1));  // element 0 of angle_deg is already at its minimum
      std::string text;
      for (const double element : list) {
        if (!text.empty()) {
          text += ',';
        }
        text += FormatNumber(element);
      }
      return text;
    }
    default:
      return std::get<std::string>(key.default_value) + "x";
  }
}

// (dotted name, node) of every value in `table`, nested tables flattened.
void Flatten(const toml::table& table, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
  for (auto&& [k, node] : table) {
    const std::string name = prefix + std::string(k.str());
    if (const auto* sub = node.as_table()) {
      Flatten(*sub, name + ".", out);
    } else {
      out.emplace_back(name, &node);
    }
  }
}

class VehicleKeysTest : public testing_files::TempDirTest {
 protected:
  VehicleParams Params(const std::optional<fs::path>& scenario,
                       const std::vector<std::string>& sets = {}) const {
    return VehicleParamsFrom(ResolveWithVehicle(schema_, scenario, sets));
  }

  // The ConfigError message of resolving and reading the vehicle; fails the test if none.
  std::string Error(const std::optional<fs::path>& scenario,
                    const std::vector<std::string>& sets = {}) const {
    try {
      Params(scenario, sets);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError";
    return "";
  }

  // The error of resolving with `content` as the vehicle file.
  std::string VehicleFileError(const std::string& content) const {
    return Error(std::nullopt, {"vehicle.file=" + WriteFile("car.toml", content).string()});
  }

  fs::path VehicleFile() const { return dir_ / "car.toml"; }

  static fs::path Asset(const std::string& name) { return AssetDir() / "vehicles" / name; }

  const ConfigSchema schema_ = BuildSchema();
};

TEST_F(VehicleKeysTest, EveryFieldIsAKeyAndEveryKeyAField) {
  std::set<std::string> fields;
  for (const auto& [name, same] : CompareFields(VehicleParams{}, VehicleParams{})) {
    EXPECT_TRUE(fields.insert("vehicle." + name).second) << name;
  }
  std::set<std::string> keys;
  for (const ConfigKey* key : FieldKeys(schema_)) {
    keys.insert(key->name);
  }
  EXPECT_EQ(keys, fields);
  const ConfigKey* file = schema_.Find("vehicle.file");
  ASSERT_NE(file, nullptr);
  EXPECT_EQ(file->type, ConfigType::kPath);
  EXPECT_EQ(schema_.Find("vehicle.powertrain.abs")->type, ConfigType::kBool);
  EXPECT_EQ(schema_.Find("vehicle.aero.c_side")->type, ConfigType::kFloatList);
}

TEST_F(VehicleKeysTest, EachKeySetsExactlyItsField) {
  for (const ConfigKey* key : FieldKeys(schema_)) {
    const std::string set = key->name + "=" + Perturbed(*key);
    // Without the vehicle file, so that only the schema defaults are compared.
    const VehicleParams params = Params(std::nullopt, {"vehicle.file=", set});
    EXPECT_THAT(DifferingKeys(params, VehicleParams{}), ElementsAre(key->name)) << set;
  }
}

TEST_F(VehicleKeysTest, SchemaDefaultsAndSedanFileAreVehicleParamsDefaults) {
  EXPECT_THAT(
      DifferingKeys(VehicleParamsFrom(Config::Resolve(schema_, std::nullopt, {})), VehicleParams{}),
      ElementsAre());
  const Config config = ResolveWithVehicle(schema_, std::nullopt, {});
  EXPECT_EQ(config.GetPath("vehicle.file"), Asset("sedan.toml"));
  EXPECT_THAT(DifferingKeys(VehicleParamsFrom(config), VehicleParams{}), ElementsAre());
  // Read on its own too, so a sedan value that differs from the default cannot hide behind it.
  const Config file_only = Config::Resolve(schema_, {{Asset("sedan.toml"), "vehicle"}}, {});
  EXPECT_TRUE(file_only == Config::Resolve(schema_, std::nullopt, {}));
}

TEST_F(VehicleKeysTest, VehicleFilesSetEveryKeyToWhatTheyWrite) {
  for (const char* file : {"sedan.toml", "compact.toml"}) {
    SCOPED_TRACE(file);
    const Config config =
        ResolveWithVehicle(schema_, std::nullopt, {"vehicle.file=" + Asset(file).string()});
    VehicleParamsFrom(config);  // consistent
    std::vector<std::pair<std::string, const toml::node*>> entries;
    const toml::table table = toml::parse_file(Asset(file).string());
    Flatten(table, "vehicle.", entries);
    std::set<std::string> written;
    for (const auto& [name, node] : entries) {
      written.insert(name);
      if (const auto* b = node->as_boolean()) {
        EXPECT_EQ(config.GetBool(name), b->get()) << name;
      } else if (const auto* s = node->as_string()) {
        EXPECT_EQ(config.GetString(name), s->get()) << name;
      } else if (const auto* array = node->as_array()) {
        std::vector<double> expected;
        for (const auto& element : *array) {
          expected.push_back(*element.value<double>());
        }
        EXPECT_EQ(config.GetFloatList(name), expected) << name;
      } else {
        EXPECT_EQ(config.GetFloat(name), *node->value<double>()) << name;
      }
    }
    for (const ConfigKey* key : FieldKeys(schema_)) {
      EXPECT_EQ(written.count(key->name), 1u) << key->name << " missing";
    }
  }
}

TEST_F(VehicleKeysTest, CompactDiffersInMassGeometryInertiaAndSuspension) {
  const VehicleParams compact =
      Params(std::nullopt, {"vehicle.file=" + Asset("compact.toml").string()});
  EXPECT_EQ(compact.name, "compact");
  EXPECT_EQ(compact.mass_kg, 1250.0);
  EXPECT_EQ(compact.cg_to_front_m, 1.0);
  EXPECT_EQ(compact.cg_to_rear_m, 1.5);
  EXPECT_EQ(compact.rear.track_m, 1.46);
  EXPECT_EQ(compact.tyre.r0_m, 0.311);
  EXPECT_EQ(compact.aero.c_drag[0], 0.32);
  EXPECT_TRUE(compact.powertrain.abs);
  const auto differing = DifferingKeys(compact, VehicleParams{});
  for (const char* name : {"vehicle.mass_kg", "vehicle.cg_to_front_m", "vehicle.yaw_inertia_kgm2",
                           "vehicle.front.spring_rate_npm", "vehicle.rear.spring_rate_npm",
                           "vehicle.front.track_m", "vehicle.tyre.r0_m"}) {
    EXPECT_NE(std::find(differing.begin(), differing.end(), name), differing.end()) << name;
  }
}

TEST_F(VehicleKeysTest, ScenarioOverridesVehicleFileAndSetOverridesBoth) {
  WriteFile("vehicles/car.toml",
            "name = \"car\"\nmass_kg = 1681.0\n[front]\nspring_rate_npm = 20e3\n"
            "damping_bump_nspm = 1.1e3\n");
  // The scenario names the vehicle file relative to itself and overrides one of its keys.
  const fs::path scenario = WriteFile("scenario.toml",
                                      "[vehicle]\nfile = \"vehicles/car.toml\"\n"
                                      "[vehicle.front]\nspring_rate_npm = 21e3\n");
  const Config config = ResolveWithVehicle(schema_, scenario, {});
  EXPECT_EQ(config.GetPath("vehicle.file"), dir_ / "vehicles/car.toml");
  VehicleParams params = VehicleParamsFrom(config);
  EXPECT_EQ(params.name, "car");
  EXPECT_EQ(params.front.spring_rate_npm, 21e3);
  EXPECT_EQ(params.front.damping_bump_nspm, 1.1e3);
  EXPECT_EQ(params.rear.spring_rate_npm, VehicleParams{}.rear.spring_rate_npm);

  params = Params(scenario, {"vehicle.front.spring_rate_npm=22e3", "vehicle.name=set"});
  EXPECT_EQ(params.front.spring_rate_npm, 22e3);
  EXPECT_EQ(params.name, "set");
  EXPECT_EQ(params.front.damping_bump_nspm, 1.1e3);

  // --set also chooses the vehicle file over the scenario's.
  params = Params(scenario, {"vehicle.file=" + Asset("compact.toml").string()});
  EXPECT_EQ(params.name, "compact");
  EXPECT_EQ(params.front.spring_rate_npm, 21e3);  // the scenario still overrides the file
}

TEST_F(VehicleKeysTest, EmptyVehicleFileMeansSchemaDefaults) {
  EXPECT_THAT(DifferingKeys(Params(std::nullopt, {"vehicle.file="}), VehicleParams{}),
              ElementsAre());
}

TEST_F(VehicleKeysTest, UnknownKeyInVehicleFileNamesFileAndFullKey) {
  std::string message = VehicleFileError("mass_kg = 1681.0\n[front]\nspring_rate = 28e3\n");
  EXPECT_THAT(message, HasSubstr(VehicleFile().string() +
                                 ": line 3: unknown key 'vehicle.front.spring_rate'"));
  EXPECT_THAT(message, HasSubstr("did you mean 'vehicle.front.spring_rate_npm'?"));

  EXPECT_THAT(VehicleFileError("[vehicle]\nmass_kg = 1681.0\n"),
              HasSubstr("line 2: unknown key 'vehicle.vehicle.mass_kg' (keys in this file are "
                        "relative to 'vehicle': write 'mass_kg')"));
  EXPECT_THAT(VehicleFileError("track.sample_spacing_m = 0.05\n"),
              HasSubstr("unknown key 'vehicle.track.sample_spacing_m' (keys in this file are "
                        "relative to 'vehicle'; set 'track.sample_spacing_m' in the scenario"));
}

TEST_F(VehicleKeysTest, OutOfRangeInVehicleFileNamesFileLineAndRange) {
  EXPECT_THAT(VehicleFileError("name = \"bad\"\n\nmass_kg = -1.0\n"),
              HasSubstr(VehicleFile().string() +
                        ": line 3: key 'vehicle.mass_kg' must be in (0, 10000] kg, got -1"));
  EXPECT_THAT(VehicleFileError("[aero]\nc_drag = [0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, -0.1]\n"),
              HasSubstr("key 'vehicle.aero.c_drag' must have every element "
                        "in [0, 5], got -0.1 at index 8"));
  EXPECT_THAT(VehicleFileError("[powertrain]\nabs = 1\n"),
              HasSubstr("key 'vehicle.powertrain.abs' expects a boolean"));
}

TEST_F(VehicleKeysTest, VehicleFileMayNotNameAVehicleFile) {
  EXPECT_THAT(VehicleFileError("mass_kg = 1681.0\nfile = \"other.toml\"\n"),
              HasSubstr(VehicleFile().string() +
                        ": line 2: key 'vehicle.file' cannot be set in the file it selects"));
}

TEST_F(VehicleKeysTest, InconsistentAxleMassesAreRejected) {
  EXPECT_THAT(Error(std::nullopt, {"vehicle.front_axle_mass_kg=900"}),
              HasSubstr("vehicle.front_axle_mass_kg + vehicle.rear_axle_mass_kg = 1709.4 kg must "
                        "equal vehicle.mass_kg = 1681 kg within 0.1 %"));
  const std::string balance = Error(std::nullopt, {"vehicle.cg_to_front_m=1.2"});
  EXPECT_THAT(balance, HasSubstr("vehicle.front_axle_mass_kg / vehicle.mass_kg = 0.518501 must "
                                 "equal vehicle.cg_to_rear_m / (vehicle.cg_to_front_m + "
                                 "vehicle.cg_to_rear_m) = 0.538462 within 0.5 %"));
  EXPECT_THAT(balance, Not(HasSubstr("within 0.1 %")));
  // Within the tolerances: 0.03 % on the sum, 0.06 % on the balance.
  EXPECT_EQ(Params(std::nullopt, {"vehicle.front_axle_mass_kg=872.1"}).front_axle_mass_kg, 872.1);
}

TEST_F(VehicleKeysTest, OtherCrossFieldChecksNameTheirKeys) {
  EXPECT_THAT(Error(std::nullopt, {"vehicle.rear.unsprung_mass_kg=405"}),
              HasSubstr("2 x vehicle.rear.unsprung_mass_kg = 810 kg must be less than "
                        "vehicle.rear_axle_mass_kg = 809.4 kg"));
  EXPECT_THAT(Error(std::nullopt, {"vehicle.yaw_inertia_kgm2=300"}),
              HasSubstr("vehicle.yaw_inertia_kgm2 = 300 kg m^2 must exceed the unsprung corners"));
  EXPECT_THAT(Error(std::nullopt, {"vehicle.aero.c_side=0,1"}),
              HasSubstr("key 'vehicle.aero.c_side' must have 9 elements, one per angle of "
                        "vehicle.aero.angle_deg, got 2"));
  EXPECT_THAT(Error(std::nullopt, {"vehicle.aero.angle_deg=0,5,10,15,20,30,40,40,90"}),
              HasSubstr("vehicle.aero.angle_deg must be strictly increasing, got 40 after 40 at "
                        "index 7"));
}

TEST_F(VehicleKeysTest, ResolvedTomlRepeatsTheRun) {
  const Config original = ResolveWithVehicle(
      schema_, std::nullopt,
      {"vehicle.file=" + Asset("compact.toml").string(), "vehicle.front.spring_rate_npm=23456.7",
       "vehicle.powertrain.abs=false", "vehicle.aero.c_yaw=0,0.1,0.1,0.1,0.1,0.1,0.1,0.1,1e-7"});
  const fs::path resolved = WriteFile("run/config.resolved.toml", original.ToToml());
  const Config again = ResolveWithVehicle(schema_, resolved, {});
  EXPECT_TRUE(again == original);
  EXPECT_THAT(DifferingKeys(VehicleParamsFrom(again), VehicleParamsFrom(original)), ElementsAre());
  EXPECT_EQ(VehicleParamsFrom(again).front.spring_rate_npm, 23456.7);
  EXPECT_FALSE(VehicleParamsFrom(again).powertrain.abs);
}

TEST_F(VehicleKeysTest, ListShowsVehicleKeys) {
  const std::string list = BuildSchema().FormatList();
  for (const char* name : {"vehicle.file", "vehicle.mass_kg", "vehicle.front.spring_rate_npm",
                           "vehicle.rear.track_m", "vehicle.steering.rate_limit_dps",
                           "vehicle.powertrain.abs", "vehicle.tyre.pcx1", "vehicle.aero.c_side"}) {
    EXPECT_THAT(list, HasSubstr(name));
  }
  EXPECT_THAT(list, HasSubstr("vehicles/sedan.toml"));
  EXPECT_THAT(list, HasSubstr("(0, 10000]"));
}

}  // namespace
}  // namespace teleopsim::app
