#include "app/sim/run_settings.h"

namespace teleopsim::app {

const std::vector<ModeInfo>& Modes() {
  static const std::vector<ModeInfo> modes = {
      {Mode::kNoDelayLookahead, "nodelay-lookahead", DriverKind::kLookahead, false, false, true,
       false},
      {Mode::kDelayLookahead, "delay-lookahead", DriverKind::kLookahead, true, false, true, false},
      {Mode::kSmithLookahead, "smith-lookahead", DriverKind::kLookahead, true, true, true, false},
      {Mode::kNoDelayStanley, "nodelay-stanley", DriverKind::kStanley, false, false, true, false},
      {Mode::kDelayStanley, "delay-stanley", DriverKind::kStanley, true, false, true, false},
      {Mode::kSmithStanley, "smith-stanley", DriverKind::kStanley, true, true, true, false},
      {Mode::kNoDelaySrpt, "nodelay-srpt", DriverKind::kReferencePose, false, false, true, false},
      {Mode::kDelaySrpt, "delay-srpt", DriverKind::kReferencePose, true, false, true, false},
      {Mode::kHumanSrpt, "human-srpt", DriverKind::kReferencePose, true, false, true, true},
      {Mode::kHumanDirect, "human-direct", DriverKind::kHumanSteering, true, false, true, true},
      {Mode::kHumanSmith, "human-smith", DriverKind::kHumanSteering, true, true, true, true},
  };
  return modes;
}

std::optional<ModeInfo> FindMode(std::string_view name) {
  for (const ModeInfo& m : Modes()) {
    if (name == m.name)
      return m;
  }
  return std::nullopt;
}

std::string AvailableModeNames() {
  std::string out;
  for (const ModeInfo& m : Modes()) {
    if (m.available)
      out += std::string(out.empty() ? "" : ", ") + m.name;
  }
  return out;
}

}  // namespace teleopsim::app
