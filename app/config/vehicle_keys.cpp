#include "app/config/vehicle_keys.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "app/config/config_keys.h"
#include "app/config/data_dir.h"

namespace teleopsim::app {
namespace {

using physics::AeroParams;
using physics::AxleSuspensionParams;
using physics::VehicleParams;

constexpr std::string_view kTable = "vehicle";
// Relative tolerances of the cross-field checks.
constexpr double kMassSumTolerance = 1e-3;
constexpr double kMassBalanceTolerance = 5e-3;

std::string FullName(std::string_view relative) {
  return std::string(kTable) + "." + std::string(relative);
}

// Unit and allowed range of a numeric key.
struct Range {
  std::string_view unit;
  double min = 0.0;
  double max = 0.0;
  bool min_exclusive = false;
};

// (0, max] in `unit`.
Range Positive(double max, std::string_view unit = {}) {
  return {unit, 0.0, max, true};
}
// [min, max] in `unit`.
Range Within(double min, double max, std::string_view unit = {}) {
  return {unit, min, max, false};
}

using Table = std::array<double, AeroParams::kTable>;

// Every field of VehicleParams once, with its key name relative to "vehicle.", range and help, so
// the schema and the reader cannot disagree. `V` has Number, List, Flag and Text members.
template <class V>
void VisitAxle(V& v, const std::string& axle, AxleSuspensionParams& a) {
  v.Number(axle + "spring_rate_npm", a.spring_rate_npm, Positive(1e6, "N/m"),
           "wheel rate of one corner spring");
  v.Number(axle + "damping_bump_nspm", a.damping_bump_nspm, Within(0, 1e5, "N s/m"),
           "corner damper in compression");
  v.Number(axle + "damping_rebound_nspm", a.damping_rebound_nspm, Within(0, 1e5, "N s/m"),
           "corner damper in extension");
  v.Number(axle + "anti_roll_nm_per_rad", a.anti_roll_nm_per_rad, Within(0, 1e6, "N m/rad"),
           "roll stiffness of the axle's anti-roll bar");
  v.Number(axle + "bump_travel_m", a.bump_travel_m, Positive(0.5, "m"),
           "suspension travel from static to the bump stop");
  v.Number(axle + "rebound_travel_m", a.rebound_travel_m, Positive(0.5, "m"),
           "suspension travel from static to the rebound stop");
  v.Number(axle + "stop_rate_npm", a.stop_rate_npm, Positive(1e8, "N/m"),
           "bump and rebound stop stiffness");
  v.Number(axle + "track_m", a.track_m, Positive(3, "m"), "track width");
  v.Number(axle + "unsprung_mass_kg", a.unsprung_mass_kg, Positive(500, "kg"),
           "one corner: wheel, hub, brake, half the links");
  v.Number(axle + "wheel_inertia_kgm2", a.wheel_inertia_kgm2, Positive(50, "kg m^2"),
           "spin inertia of one wheel incl. its driveline share");
}

template <class V>
void VisitTyre(V& v, physics::TyreParams& t) {
  v.Number("tyre.fnomin_n", t.fnomin_n, Positive(5e4, "N"), "FNOMIN, nominal load");
  v.Number("tyre.lfzo", t.lfzo, Positive(10), "LFZO, nominal-load scale");
  v.Number("tyre.r0_m", t.r0_m, Positive(1.5, "m"), "R0, unloaded radius");
  v.Number("tyre.vertical_stiffness_npm", t.vertical_stiffness_npm, Positive(1e7, "N/m"),
           "vertical contact stiffness");
  v.Number("tyre.vertical_damping_nspm", t.vertical_damping_nspm, Within(0, 1e5, "N s/m"),
           "vertical contact damping");
  v.Number("tyre.pcx1", t.pcx1, Positive(10), "PCX1, longitudinal shape factor Cx");
  v.Number("tyre.pdx1", t.pdx1, Positive(10), "PDX1, longitudinal peak friction at Fz0'");
  v.Number("tyre.pdx2", t.pdx2, Within(-10, 10), "PDX2, peak friction change with load");
  v.Number("tyre.pex1", t.pex1, Within(-10, 1), "PEX1, longitudinal curvature Ex at Fz0'");
  v.Number("tyre.pex2", t.pex2, Within(-10, 10), "PEX2, curvature change with load");
  v.Number("tyre.pex3", t.pex3, Within(-10, 10), "PEX3, curvature change with load squared");
  v.Number("tyre.pkx1", t.pkx1, Positive(200), "PKX1, slip stiffness Kx / Fz at Fz0'");
  v.Number("tyre.pkx2", t.pkx2, Within(-100, 100), "PKX2, slip stiffness change with load");
  v.Number("tyre.pkx3", t.pkx3, Within(-10, 10), "PKX3, exponent of the Kx change with load");
  v.Number("tyre.pcy1", t.pcy1, Positive(10), "PCY1, lateral shape factor Cy");
  v.Number("tyre.pdy1", t.pdy1, Positive(10), "PDY1, lateral peak friction at Fz0'");
  v.Number("tyre.pdy2", t.pdy2, Within(-10, 10), "PDY2, peak friction change with load");
  v.Number("tyre.pey1", t.pey1, Within(-10, 1), "PEY1, lateral curvature Ey at Fz0'");
  v.Number("tyre.pey2", t.pey2, Within(-10, 10), "PEY2, curvature change with load");
  v.Number("tyre.pky1", t.pky1, Within(-200, -1, "1/rad"),
           "PKY1, max cornering stiffness / Fz0' (ISO sign, negative)");
  v.Number("tyre.pky2", t.pky2, Positive(20), "PKY2, load at max cornering stiffness / Fz0'");
  v.Number("tyre.pty1", t.pty1, Positive(20), "PTY1, peak lateral relaxation length / R0");
  v.Number("tyre.pty2", t.pty2, Positive(20), "PTY2, load at the peak relaxation length / Fz0'");
  v.Number("tyre.sigma_k_m", t.sigma_k_m, Positive(5, "m"), "longitudinal relaxation length");
  v.Number("tyre.v_low_mps", t.v_low_mps, Positive(20, "m/s"),
           "speed where the low-speed damping has faded out");
  v.Number("tyre.low_speed_damping_ratio", t.low_speed_damping_ratio, Within(0, 5),
           "tread damping at standstill, of critical");
  v.Number("tyre.airborne_relaxation_s", t.airborne_relaxation_s, Positive(1, "s"),
           "carcass spring-back time constant off the ground");
}

template <class V>
void VisitVehicle(V& v, VehicleParams& p) {
  v.Text("name", p.name, "vehicle name for reports");
  v.Number("mass_kg", p.mass_kg, Positive(1e4, "kg"), "whole vehicle");
  v.Number("yaw_inertia_kgm2", p.yaw_inertia_kgm2, Positive(1e5, "kg m^2"),
           "whole vehicle about the CG");
  v.Number("front_axle_mass_kg", p.front_axle_mass_kg, Positive(1e4, "kg"),
           "static front axle load / g");
  v.Number("rear_axle_mass_kg", p.rear_axle_mass_kg, Positive(1e4, "kg"),
           "static rear axle load / g");
  v.Number("cg_to_front_m", p.cg_to_front_m, Positive(5, "m"), "lF, CG to front axle");
  v.Number("cg_to_rear_m", p.cg_to_rear_m, Positive(5, "m"), "lR, CG to rear axle");
  v.Number("cg_height_m", p.cg_height_m, Positive(3, "m"), "CG height of the whole vehicle");
  v.Number("sprung_roll_inertia_kgm2", p.sprung_roll_inertia_kgm2, Positive(5e4, "kg m^2"),
           "sprung mass about its roll axis");
  v.Number("sprung_pitch_inertia_kgm2", p.sprung_pitch_inertia_kgm2, Positive(1e5, "kg m^2"),
           "sprung mass about its pitch axis");
  VisitAxle(v, "front.", p.front);
  VisitAxle(v, "rear.", p.rear);

  auto& s = p.steering;
  v.Number("steering.ratio", s.ratio, Positive(100), "steering-wheel angle / road-wheel angle");
  v.Number("steering.rate_limit_dps", s.rate_limit_dps, Positive(3600, "deg/s"),
           "actuator rate limit at the steering wheel");
  v.Number("steering.max_road_wheel_deg", s.max_road_wheel_deg, Positive(60, "deg"),
           "road-wheel angle limit");
  v.Number("steering.ackermann", s.ackermann, Within(0, 1), "0 parallel steer, 1 full Ackermann");
  v.Number("steering.compliance_rad_per_n", s.compliance_rad_per_n, Within(0, 1e-4, "rad/N"),
           "front toe-out per N of axle lateral force");

  auto& d = p.powertrain;
  v.Number("powertrain.max_drive_torque_nm", d.max_drive_torque_nm, Within(0, 2e4, "N m"),
           "drive torque limit, sum of the front wheels");
  v.Number("powertrain.max_power_w", d.max_power_w, Positive(2e6, "W"),
           "power limit at the wheels");
  v.Number("powertrain.max_brake_front_nm", d.max_brake_front_nm, Within(0, 2e4, "N m"),
           "brake torque limit per front wheel");
  v.Number("powertrain.max_brake_rear_nm", d.max_brake_rear_nm, Within(0, 2e4, "N m"),
           "brake torque limit per rear wheel");
  v.Number("powertrain.brake_balance_front", d.brake_balance_front, Within(0, 1),
           "share of brake torque on the front axle");
  v.Number("powertrain.rolling_resistance", d.rolling_resistance, Within(0, 0.1),
           "rolling resistance coefficient");
  v.Number("powertrain.max_accel_mps2", d.max_accel_mps2, Positive(20, "m/s^2"),
           "acceleration request limit");
  v.Number("powertrain.max_decel_mps2", d.max_decel_mps2, Positive(20, "m/s^2"),
           "deceleration request limit");
  v.Flag("powertrain.traction_control", d.traction_control,
         "hold the driven wheels near peak slip");
  v.Flag("powertrain.abs", d.abs, "hold braked wheels near peak slip");
  v.Number("powertrain.slip_target", d.slip_target, Positive(1), "TC/ABS slip ratio target");

  VisitTyre(v, p.tyre);

  auto& a = p.aero;
  v.Number("aero.frontal_area_m2", a.frontal_area_m2, Positive(20, "m^2"), "reference area A");
  v.Number("aero.ref_length_m", a.ref_length_m, Positive(20, "m"),
           "reference length l for moments");
  v.Number("aero.air_density", a.air_density, Positive(5, "kg/m^3"), "rho");
  v.List("aero.angle_deg", a.angle_deg, Within(0, 90, "deg"),
         "relative-wind angles of the coefficient tables, increasing");
  v.List("aero.c_drag", a.c_drag, Within(0, 5), "drag coefficient at each angle");
  v.List("aero.c_side", a.c_side, Within(-5, 5), "side-force coefficient at each angle");
  v.List("aero.c_yaw", a.c_yaw, Within(-5, 5), "yaw-moment coefficient at each angle");
  v.List("aero.c_roll", a.c_roll, Within(-5, 5), "roll-moment coefficient at each angle");
}

// Adds each field as a key whose default is the field's value.
class SchemaWriter {
 public:
  explicit SchemaWriter(ConfigSchema& schema) : schema_(schema) {}

  void Number(std::string_view name, double value, const Range& range, std::string_view help) {
    schema_.Add(Key(name, ConfigType::kFloat, value, range, help));
  }
  void List(std::string_view name, const Table& value, const Range& range, std::string_view help) {
    schema_.Add(Key(name, ConfigType::kFloatList, std::vector<double>(value.begin(), value.end()),
                    range, help));
  }
  void Flag(std::string_view name, bool value, std::string_view help) {
    schema_.Add(Key(name, ConfigType::kBool, value, {}, help));
  }
  void Text(std::string_view name, const std::string& value, std::string_view help) {
    ConfigKey key = Key(name, ConfigType::kString, value, {}, help);
    key.is_name = true;  // the one text field, the car's name, goes into summary.json and the HUD
    schema_.Add(std::move(key));
  }

 private:
  static ConfigKey Key(std::string_view name, ConfigType type, ConfigValue value,
                       const Range& range, std::string_view help) {
    ConfigKey key{.name = FullName(name),
                  .type = type,
                  .default_value = std::move(value),
                  .unit = std::string(range.unit),
                  .help = std::string(help)};
    if (type == ConfigType::kFloat || type == ConfigType::kFloatList) {
      key.min = range.min;
      key.max = range.max;
      key.min_exclusive = range.min_exclusive;
    }
    return key;
  }

  ConfigSchema& schema_;
};

// Sets each field from the resolved configuration.
class ParamsReader {
 public:
  explicit ParamsReader(const Config& config) : config_(config) {}

  void Number(std::string_view name, double& field, const Range&, std::string_view) {
    field = config_.GetFloat(FullName(name));
  }
  // The only check that cannot wait for the cross-field pass: the table must fit the array.
  void List(std::string_view name, Table& field, const Range&, std::string_view) {
    const auto& list = config_.GetFloatList(FullName(name));
    if (list.size() != field.size()) {
      throw ConfigError("key '" + FullName(name) + "' must have " + std::to_string(field.size()) +
                        " elements, one per angle of vehicle.aero.angle_deg, got " +
                        std::to_string(list.size()));
    }
    std::copy(list.begin(), list.end(), field.begin());
  }
  void Flag(std::string_view name, bool& field, std::string_view) {
    field = config_.GetBool(FullName(name));
  }
  void Text(std::string_view name, std::string& field, std::string_view) {
    field = config_.GetString(FullName(name));
  }

 private:
  const Config& config_;
};

// Short form for messages; FormatNumber would print every digit of 871.6 / 1681.
std::string Show(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.6g", value);
  return buffer.data();
}

// Contradictions between fields, each naming its keys; empty when there are none.
std::vector<std::string> CrossFieldProblems(const VehicleParams& p) {
  std::vector<std::string> problems;
  const double axle_sum = p.front_axle_mass_kg + p.rear_axle_mass_kg;
  if (std::abs(axle_sum - p.mass_kg) > kMassSumTolerance * p.mass_kg) {
    problems.push_back(
        "vehicle.front_axle_mass_kg + vehicle.rear_axle_mass_kg = " + Show(axle_sum) +
        " kg must equal vehicle.mass_kg = " + Show(p.mass_kg) + " kg within 0.1 %");
  }
  const double mass_share = p.front_axle_mass_kg / p.mass_kg;
  const double cg_share = p.cg_to_rear_m / p.wheelbase();
  if (std::abs(mass_share / cg_share - 1.0) > kMassBalanceTolerance) {
    problems.push_back("vehicle.front_axle_mass_kg / vehicle.mass_kg = " + Show(mass_share) +
                       " must equal vehicle.cg_to_rear_m / (vehicle.cg_to_front_m + "
                       "vehicle.cg_to_rear_m) = " +
                       Show(cg_share) + " within 0.5 % (static balance about the CG)");
  }
  struct Axle {
    const char* name;
    const AxleSuspensionParams& params;
    double axle_mass_kg;
    double cg_distance_m;
  };
  double unsprung_yaw_inertia = 0.0;
  for (const Axle& axle : {Axle{"front", p.front, p.front_axle_mass_kg, p.cg_to_front_m},
                           Axle{"rear", p.rear, p.rear_axle_mass_kg, p.cg_to_rear_m}}) {
    const double unsprung = 2.0 * axle.params.unsprung_mass_kg;
    if (unsprung >= axle.axle_mass_kg) {
      problems.push_back(std::string("2 x vehicle.") + axle.name + ".unsprung_mass_kg = " +
                         Show(unsprung) + " kg must be less than vehicle." + axle.name +
                         "_axle_mass_kg = " + Show(axle.axle_mass_kg) + " kg");
    }
    const double half_track = 0.5 * axle.params.track_m;
    unsprung_yaw_inertia +=
        unsprung * (axle.cg_distance_m * axle.cg_distance_m + half_track * half_track);
  }
  // The sprung body gets the whole-vehicle inertia minus the wheels' share.
  if (unsprung_yaw_inertia >= p.yaw_inertia_kgm2) {
    problems.push_back("vehicle.yaw_inertia_kgm2 = " + Show(p.yaw_inertia_kgm2) +
                       " kg m^2 must exceed the unsprung corners' share " +
                       Show(unsprung_yaw_inertia) +
                       " kg m^2 (vehicle.*.unsprung_mass_kg at the axles and half tracks)");
  }
  const auto& angles = p.aero.angle_deg;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    if (angles[i] <= angles[i - 1]) {
      problems.push_back("vehicle.aero.angle_deg must be strictly increasing, got " +
                         Show(angles[i]) + " after " + Show(angles[i - 1]) + " at index " +
                         std::to_string(i));
      break;
    }
  }
  return problems;
}

}  // namespace

void AddVehicleKeys(ConfigSchema& schema) {
  schema.Add({.name = FullName("file"),
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "vehicles/sedan.toml").string(),
              .help = "vehicle file (assets/vehicles/*.toml), keys relative to 'vehicle.'"});
  VehicleParams defaults;
  SchemaWriter writer(schema);
  VisitVehicle(writer, defaults);
}

physics::VehicleParams VehicleParamsFrom(const Config& config) {
  VehicleParams params;
  ParamsReader reader(config);
  VisitVehicle(reader, params);
  const auto problems = CrossFieldProblems(params);
  if (!problems.empty()) {
    std::string message = "inconsistent vehicle parameters: " + problems.front();
    for (std::size_t i = 1; i < problems.size(); ++i) {
      message += "; " + problems[i];
    }
    throw ConfigError(message);
  }
  return params;
}

Config ResolveWithVehicle(const ConfigSchema& schema,
                          const std::optional<std::filesystem::path>& scenario,
                          const std::vector<std::string>& sets) {
  // read once for both passes: a scenario on a pipe can be read only once
  std::vector<ConfigLayer> layers;
  if (scenario) {
    layers.push_back(ConfigLayer::Read(*scenario, ""));
  }
  // The first pass only finds the vehicle file, which the scenario or a --set may choose.
  const std::filesystem::path vehicle_file =
      Config::Resolve(schema, layers, sets).GetPath(FullName("file"));
  if (!vehicle_file.empty()) {
    layers.insert(layers.begin(), ConfigLayer::Read(vehicle_file, std::string(kTable)));
  }
  return Config::Resolve(schema, layers, sets);
}

}  // namespace teleopsim::app
