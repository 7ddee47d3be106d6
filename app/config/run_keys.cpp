#include "app/config/run_keys.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/config/config_keys.h"
#include "app/config/data_dir.h"
#include "app/config/float_keys.h"
#include "control/delay_model.h"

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
// loss_model = gilbert-elliott: per sent message, one loss draw in the state, then one transition
const std::initializer_list<FloatKey<DelayModelConfig>> kGilbertElliottFloats = {
    {"ge_p_good_to_bad", &DelayModelConfig::ge_p_good_to_bad, "", 0.0, 1.0, false,
     "Gilbert-Elliott: chance per message of going from good to bad"},
    {"ge_p_bad_to_good", &DelayModelConfig::ge_p_bad_to_good, "", 0.0, 1.0, false,
     "Gilbert-Elliott: chance per message of going from bad to good (mean bad spell 1/p)"},
    {"ge_loss_good", &DelayModelConfig::ge_loss_good, "", 0.0, 1.0, false,
     "Gilbert-Elliott: chance of losing a message in the good state"},
    {"ge_loss_bad", &DelayModelConfig::ge_loss_bad, "", 0.0, 1.0, false,
     "Gilbert-Elliott: chance of losing a message in the bad state"},
};
// an outage is a pair of elements at the same index of these two lists
constexpr double kMaxOutageTimeS = 86400.0;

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

using control::NmpcParams;
const std::initializer_list<FloatKey<NmpcParams>> kNmpcFloats = {
    {"horizon_s", &NmpcParams::horizon_s, "s", 0.0, 5.0, true, "prediction horizon (paper 1 s)"},
    {"max_accel_mps2", &NmpcParams::max_accel_mps2, "m/s^2", 0.0, 10.0, true, "acceleration bound"},
    {"max_decel_mps2", &NmpcParams::max_decel_mps2, "m/s^2", 0.0, 15.0, true, "deceleration bound"},
    {"w_lon", &NmpcParams::w_lon, "1/m^2", 0.0, 1e6, false, "terminal longitudinal error"},
    {"w_lat", &NmpcParams::w_lat, "1/m^2", 0.0, 1e6, false, "terminal lateral error"},
    {"w_yaw", &NmpcParams::w_yaw, "1/rad^2", 0.0, 1e6, false, "terminal heading error"},
    {"w_steer_rate", &NmpcParams::w_steer_rate, "s/rad^2", 0.0, 1e6, false, "stage steering rate"},
    {"w_accel", &NmpcParams::w_accel, "s^3/m^2", 0.0, 1e6, false, "stage acceleration"},
    {"w_speed", &NmpcParams::w_speed, "s/m^2", 0.0, 1e6, false, "stage speed minus V_ref"},
    {"tol", &NmpcParams::tol, "", 0.0, 1.0, true, "Ipopt tol"},
    {"acceptable_tol", &NmpcParams::acceptable_tol, "", 0.0, 1.0, true, "Ipopt acceptable_tol"},
    {"warm_mu_init", &NmpcParams::warm_mu_init, "", 0.0, 1.0, true,
     "Ipopt mu_init of a warm solve (a cold one: Ipopt's 0.1)"},
    {"warm_start_push", &NmpcParams::warm_start_push, "", 0.0, 0.5, true,
     "Ipopt warm_start bound/slack/multiplier push and frac"},
    {"step_tol", &NmpcParams::step_tol, "", 0.0, 10.0, false,
     "a warm solve stops once a Newton step changed no variable by more (m, rad, m/s, rad/s, "
     "m/s^2); 0 = off"},
    {"near_limit_share", &NmpcParams::near_limit_share, "", 0.0, 10.0, false,
     "a warm start asking for this share of the estimated lateral capacity is near the limit"},
    {"near_limit_step_tol", &NmpcParams::near_limit_step_tol, "", 0.0, 10.0, false,
     "nmpc.step_tol near the friction limit; 0 = run to Ipopt's tolerance there"},
    {"realtime_deadline_ms", &NmpcParams::realtime_deadline_ms, "ms", 0.0, 1000.0, false,
     "wall-clock budget per solve; 0 = off (experiments: the iteration cap only)"},
    {"safe_speed_mps", &NmpcParams::safe_speed_mps, "m/s", 0.0, 20.0, false,
     "speed of the safe-tracker fallback"},
    {"safe_accel_mps2", &NmpcParams::safe_accel_mps2, "m/s^2", 0.0, 10.0, true,
     "speed change of the safe-tracker fallback"},
};

// the vehicle-side estimator's keys, also under nmpc.
using control::DisturbanceEstimatorParams;
const std::initializer_list<FloatKey<DisturbanceEstimatorParams>> kEstimatorFloats = {
    {"nominal_lateral_capacity_mps2", &DisturbanceEstimatorParams::nominal_capacity_mps2, "m/s^2",
     1.5, 30.0, false, "dry-road lateral-acceleration capacity the estimate starts from"},
    {"grip_recover_time_s", &DisturbanceEstimatorParams::capacity_recover_time_s, "s", 0.01, 100.0,
     false, "time constant of the capacity estimate's return to the dry value"},
    {"understeer_deg_per_g", &DisturbanceEstimatorParams::understeer_deg_per_g, "deg/g", -10.0,
     20.0, false,
     "the car's linear understeer at the road wheel, which the grip estimate does not count as "
     "saturation (teleopsim maneuver steady-circle)"},
    {"estimator_time_constant_s", &DisturbanceEstimatorParams::time_constant_s, "s", 0.001, 10.0,
     false, "low-pass of the disturbance estimate"},
};

// an integer key bound to a member of NmpcParams
struct NmpcIntKey {
  const char* name;
  int NmpcParams::*member;
  double min;
  double max;
  const char* help;
};
const std::initializer_list<NmpcIntKey> kNmpcInts = {
    {"intervals", &NmpcParams::intervals, 2, 500, "shooting intervals (paper 50)"},
    {"max_iterations", &NmpcParams::max_iterations, 1, 1000,
     "Ipopt iteration cap of a warm solve: the compute budget, with the step tolerances"},
    {"cold_max_iterations", &NmpcParams::cold_max_iterations, 1, 1000,
     "Ipopt iteration cap of a cold solve"},
    {"max_consecutive_failures", &NmpcParams::max_consecutive_failures, 1, 100,
     "failed solves in a row before the safe tracker"},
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
    {"reset.stall_time_s", &RunSettings::stall_time_s, "s", 0.0, 3600.0, false,
     "a car that gains less than 0.5 m of track this long is lost too; 0 = off"},
    {"decider.horizon_s", &RunSettings::decider_horizon_s, "s", 0.0, 5.0, true,
     "dt_H of the reference-pose decider: L_ind = V tau + max(V dt_H, lF)"},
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
    schema.Add({.name = std::string(link) + "loss_model",
                .type = ConfigType::kEnum,
                .default_value = std::string(defaults.loss_model == control::LossModel::kBernoulli
                                                 ? "bernoulli"
                                                 : "gilbert-elliott"),
                .choices = {"bernoulli", "gilbert-elliott"},
                .help = "bernoulli: loss_probability per message; gilbert-elliott: ge_* keys"});
    AddFloatKeys(schema, link, defaults, kGilbertElliottFloats);
    schema.Add({.name = std::string(link) + "outage_start_s",
                .type = ConfigType::kFloatList,
                .default_value = std::vector<double>{},
                .unit = "s",
                .min = 0.0,
                .max = kMaxOutageTimeS,
                .help = "scripted outages: send times they begin (any order, may overlap)"});
    schema.Add({.name = std::string(link) + "outage_duration_s",
                .type = ConfigType::kFloatList,
                .default_value = std::vector<double>{},
                .unit = "s",
                .min = 0.0,
                .max = kMaxOutageTimeS,
                .min_exclusive = true,
                .help = "their durations, one per outage_start_s: messages sent in [start, "
                        "start + duration) are lost"});
  }
  schema.Add({.name = "driver.lookahead.gains_file",
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "gains/lookahead.toml").string(),
              .required = true,
              .help = "k1 per speed, tuned on region A (teleopsim tune)"});
  schema.Add({.name = "driver.stanley.gains_file",
              .type = ConfigType::kPath,
              .default_value = (AssetDir() / "gains/stanley.toml").string(),
              .required = true,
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
  AddFloatKeys(schema, "nmpc.", d.srpt.nmpc, kNmpcFloats);
  for (const NmpcIntKey& k : kNmpcInts) {
    schema.Add({.name = std::string("nmpc.") + k.name,
                .type = ConfigType::kInt,
                .default_value = static_cast<std::int64_t>(d.srpt.nmpc.*k.member),
                .min = k.min,
                .max = k.max,
                .help = k.help});
  }
  schema.Add({.name = "nmpc.estimate_disturbance",
              .type = ConfigType::kBool,
              .default_value = d.srpt.estimate_disturbance,
              .help = "feed measured yaw-rate and lateral-velocity offsets to the NMPC model"});
  schema.Add({.name = "nmpc.estimate_grip",
              .type = ConfigType::kBool,
              .default_value = d.srpt.estimator.estimate_capacity,
              .help = "limit the NMPC model's lateral acceleration by a capacity estimated from "
                      "the car's own yaw rate against its steering (friction)"});
  AddFloatKeys(schema, "nmpc.", d.srpt.estimator, kEstimatorFloats);
}

namespace {

// The delays of a link's trace file, read here once for every model made from the settings.
std::vector<double> ReadTrace(const Config& config, const std::string& link) {
  const std::string key = link + "trace_file";
  const std::filesystem::path file = config.GetPath(key);
  if (file.empty()) {
    throw ConfigError("key '" + key + "' is required for " + link +
                      "kind = trace: a file with one delay in s per line");
  }
  try {
    return control::LoadDelayTrace(file);
  } catch (const std::runtime_error& e) {
    throw ConfigError("key '" + key + "': " + e.what());
  }
}

// The scripted outages of a link, from its two parallel lists.
std::vector<control::Outage> ReadOutages(const Config& config, const std::string& link) {
  const std::vector<double>& starts = config.GetFloatList(link + "outage_start_s");
  const std::vector<double>& durations = config.GetFloatList(link + "outage_duration_s");
  if (starts.size() != durations.size()) {
    throw ConfigError("key '" + link + "outage_duration_s' must have one element per element of '" +
                      link + "outage_start_s' (" + std::to_string(starts.size()) + "), got " +
                      std::to_string(durations.size()));
  }
  std::vector<control::Outage> outages;
  for (std::size_t i = 0; i < starts.size(); ++i)
    outages.push_back({.start_s = starts[i], .duration_s = durations[i]});
  return outages;
}

}  // namespace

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
    if (out->kind == control::DelayKind::kTrace)
      out->trace = ReadTrace(config, link);
    out->loss_model = config.GetString(std::string(link) + "loss_model") == "gilbert-elliott"
                          ? control::LossModel::kGilbertElliott
                          : control::LossModel::kBernoulli;
    ReadFloatKeys(config, link, out, kGilbertElliottFloats);
    out->outages = ReadOutages(config, link);
  }
  s.lookahead_gains = config.GetPath("driver.lookahead.gains_file");
  s.stanley_gains = config.GetPath("driver.stanley.gains_file");
  s.smith.model_dt_s = config.GetFloat("smith.model_dt_s");
  s.smith.reinitialise = config.GetBool("smith.reinitialise");
  ReadFloatKeys(config, "speed_controller.", &s.speed, kSpeedFloats);
  ReadFloatKeys(config, "nmpc.", &s.srpt.nmpc, kNmpcFloats);
  for (const NmpcIntKey& k : kNmpcInts) {
    s.srpt.nmpc.*k.member = static_cast<int>(config.GetInt(std::string("nmpc.") + k.name));
  }
  s.srpt.estimate_disturbance = config.GetBool("nmpc.estimate_disturbance");
  s.srpt.estimator.estimate_capacity = config.GetBool("nmpc.estimate_grip");
  ReadFloatKeys(config, "nmpc.", &s.srpt.estimator, kEstimatorFloats);
  return s;
}

}  // namespace teleopsim::app
