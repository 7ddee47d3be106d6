#include "app/sim/loop_params.h"

#include "control/gains_table.h"
#include "physics/units.h"

namespace teleopsim::app {

using units::kDegPerRad;

std::uint64_t StreamSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

control::DelayModelConfig NoDelay() {
  control::DelayModelConfig c;
  c.kind = control::DelayKind::kConstant;
  c.constant_s = 0.0;
  return c;
}

double MaxRoadWheel(const physics::VehicleParams& p) {
  return p.steering.max_road_wheel_deg / kDegPerRad;
}

control::SmithPredictorParams SmithParams(const RunSettings& s, const physics::VehicleParams& p) {
  control::SmithPredictorParams sp = s.smith;
  // the nominal model: the car's nominal geometry and actuator, nothing of mu or wind
  sp.model.wheelbase_m = p.wheelbase();
  sp.model.cg_to_rear_m = p.cg_to_rear_m;
  sp.model.steer_ratio = p.steering.ratio;
  sp.model.steer_rate_limit_dps = p.steering.rate_limit_dps;
  sp.model.max_road_wheel_rad = MaxRoadWheel(p);
  sp.tau1_s = s.mode.delayed ? s.uplink.constant_s * s.uplink.scale : 0.0;
  return sp;
}

control::SrptControllerParams SrptParams(const RunSettings& s, const physics::VehicleParams& p) {
  control::SrptControllerParams sp = s.srpt;
  // the NMPC knows the car's nominal geometry and its actuator limit
  sp.nmpc.wheelbase_m = sp.estimator.wheelbase_m = p.wheelbase();
  sp.nmpc.cg_to_rear_m = sp.estimator.cg_to_rear_m = p.cg_to_rear_m;
  sp.nmpc.max_road_wheel_rad = MaxRoadWheel(p);
  sp.steer_ratio = p.steering.ratio;
  sp.nmpc.max_steer_rate_radps = p.steering.rate_limit_dps / kDegPerRad / p.steering.ratio;
  return sp;
}

double DriverGain(const RunSettings& s) {
  if (s.mode.driver == DriverKind::kReferencePose)
    return 0.0;
  if (s.gain_override > 0.0)
    return s.gain_override;
  const bool lookahead = s.mode.driver == DriverKind::kLookahead;
  return control::GainsTable::Load(lookahead ? s.lookahead_gains : s.stanley_gains).At(s.speed_kmh);
}

}  // namespace teleopsim::app
