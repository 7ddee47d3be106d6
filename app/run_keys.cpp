#include "app/run_keys.h"

#include <string>

#include "app/config_keys.h"
#include "app/float_keys.h"

namespace teleopsim::app {
namespace {

using control::DelayModelConfig;
const std::initializer_list<FloatKey<DelayModelConfig>> kDelayFloats = {
    {"constant_s", &DelayModelConfig::constant_s, "s", 0.0, 5.0, false, "constant delay"},
    {"gev_xi", &DelayModelConfig::xi, "", 0.0, 2.0, true, "GEV shape xi"},
    {"gev_mu_s", &DelayModelConfig::mu_s, "s", 0.0, 5.0, false, "GEV location"},
    {"gev_sigma_s", &DelayModelConfig::sigma_s, "s", 0.0, 1.0, true, "GEV scale"},
    {"truncate_s", &DelayModelConfig::truncate_s, "s", 0.0, 10.0, true,
     "GEV draws above are redrawn"},
    {"loss_probability", &DelayModelConfig::loss_probability, "", 0.0, 1.0, false,
     "each message independently lost"},
    {"scale", &DelayModelConfig::scale, "", 0.0, 10.0, true, "multiplies every delay"},
};

using control::SpeedControllerParams;
const std::initializer_list<FloatKey<SpeedControllerParams>> kSpeedFloats = {
    {"kp", &SpeedControllerParams::kp, "1/s", 0.0, 20.0, false, "proportional gain"},
    {"ki", &SpeedControllerParams::ki, "1/s^2", 0.0, 20.0, false, "integral gain"},
    {"integral_limit", &SpeedControllerParams::integral_limit, "m/s^2", 0.0, 20.0, false,
     "anti-windup bound of the integral term"},
    {"max_accel_mps2", &SpeedControllerParams::max_accel_mps2, "m/s^2", 0.0, 10.0, true,
     "acceleration request bound"},
    {"max_decel_mps2", &SpeedControllerParams::max_decel_mps2, "m/s^2", 0.0, 15.0, true,
     "deceleration request bound"},
};

const std::initializer_list<FloatKey<RunSettings>> kRunFloats = {
    {"run.speed_kmh", &RunSettings::speed_kmh, "km/h", 0.0, 60.0, true, "V_ref"},
    {"run.max_time_s", &RunSettings::max_time_s, "s", 1.0, 3600.0, false,
     "a run stops here if the track is not done"},
    {"driver.lookahead.k2_s", &RunSettings::lookahead_k2_s, "s", 0.0, 5.0, true,
     "look-ahead time k2 (paper 0.9)"},
    {"reset.cte_m", &RunSettings::reset_cte_m, "m", 0.0, 50.0, true,
     "a region past this cross-track error is reset at its end"},
    {"reset.heading_deg", &RunSettings::reset_heading_deg, "deg", 0.0, 180.0, true,
     "a region past this heading error is reset at its end"},
    {"reset.lost_cte_m", &RunSettings::lost_cte_m, "m", 0.0, 100.0, true,
     "past this the car is lost: its region ends at once"},
};

}  // namespace

void AddRunKeys(ConfigSchema& schema) {
  const RunSettings d;
  std::vector<std::string> modes;
  for (const ModeInfo& m : Modes())
    modes.emplace_back(m.name);
  schema.Add({.name = "run.mode",
              .type = ConfigType::kEnum,
              .default_value = std::string(d.mode.name),
              .choices = modes,
              .help = "teleoperation mode (paper section IV)"});
  schema.Add({.name = "run.seed",
              .type = ConfigType::kInt,
              .default_value = static_cast<std::int64_t>(d.seed),
              .min = 0.0,
              .max = 4.0e18,
              .help = "seed of the network delay draws"});
  AddFloatKeys(schema, "", d, kRunFloats);
  schema.Add({.name = "operator.rate_hz",
              .type = ConfigType::kInt,
              .default_value = static_cast<std::int64_t>(d.operator_rate_hz),
              .unit = "Hz",
              .min = 1.0,
              .max = 1000.0,
              .help = "state sampler, driver model and both links (paper 30)"});
  schema.Add({.name = "record.rate_hz",
              .type = ConfigType::kInt,
              .default_value = static_cast<std::int64_t>(d.record_rate_hz),
              .unit = "Hz",
              .min = 1.0,
              .max = 1000.0,
              .help = "timeseries.csv rows"});
  for (const auto& [link, defaults] :
       {std::pair{"delay.downlink.", d.downlink}, std::pair{"delay.uplink.", d.uplink}}) {
    schema.Add(
        {.name = std::string(link) + "kind",
         .type = ConfigType::kEnum,
         .default_value = std::string(defaults.kind == control::DelayKind::kGev     ? "gev"
                                      : defaults.kind == control::DelayKind::kTrace ? "trace"
                                                                                    : "constant"),
         .choices = {"constant", "gev", "trace"},
         .help = "delay model of the link"});
    AddFloatKeys(schema, link, defaults, kDelayFloats);
    schema.Add({.name = std::string(link) + "trace_file",
                .type = ConfigType::kPath,
                .default_value = std::string(),
                .help = "delay trace, one delay in s per line (kind = trace)"});
  }
  schema.Add({.name = "driver.lookahead.gains_file",
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "gains/lookahead.toml").string(),
              .help = "k1 per speed, tuned on region A (teleopsim tune)"});
  schema.Add({.name = "driver.stanley.gains_file",
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "gains/stanley.toml").string(),
              .help = "k per speed, tuned on region A (teleopsim tune)"});
  schema.Add({.name = "smith.model_dt_s",
              .type = ConfigType::kFloat,
              .default_value = d.smith.model_dt_s,
              .unit = "s",
              .min = 1e-4,
              .max = 0.05,
              .help = "integration step of the nominal model"});
  schema.Add({.name = "smith.reinitialise",
              .type = ConfigType::kBool,
              .default_value = d.smith.reinitialise,
              .help = "re-initialise the model from each frame instead of free running"});
  AddFloatKeys(schema, "speed_controller.", d.speed, kSpeedFloats);
}

RunSettings RunSettingsFrom(const Config& config) {
  RunSettings s;
  s.mode = *FindMode(config.GetString("run.mode"));
  s.seed = static_cast<std::uint64_t>(config.GetInt("run.seed"));
  ReadFloatKeys(config, "", &s, kRunFloats);
  s.dt = config.GetFloat("plant.dt_s");
  s.operator_rate_hz = static_cast<double>(config.GetInt("operator.rate_hz"));
  s.record_rate_hz = static_cast<double>(config.GetInt("record.rate_hz"));
  for (auto [link, out] :
       {std::pair{"delay.downlink.", &s.downlink}, std::pair{"delay.uplink.", &s.uplink}}) {
    const std::string& kind = config.GetString(std::string(link) + "kind");
    out->kind = kind == "gev"     ? control::DelayKind::kGev
                : kind == "trace" ? control::DelayKind::kTrace
                                  : control::DelayKind::kConstant;
    ReadFloatKeys(config, link, out, kDelayFloats);
    out->trace_file = config.GetPath(std::string(link) + "trace_file");
  }
  s.lookahead_gains = config.GetPath("driver.lookahead.gains_file");
  s.stanley_gains = config.GetPath("driver.stanley.gains_file");
  s.smith.model_dt_s = config.GetFloat("smith.model_dt_s");
  s.smith.reinitialise = config.GetBool("smith.reinitialise");
  ReadFloatKeys(config, "speed_controller.", &s.speed, kSpeedFloats);
  return s;
}

}  // namespace teleopsim::app
