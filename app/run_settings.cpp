#include "app/run_settings.h"

namespace teleopsim::app {

const std::vector<ModeInfo>& Modes() {
  static const std::vector<ModeInfo> modes = {
      {Mode::kNoDelayLookahead, "nodelay-lookahead", DriverKind::kLookahead, false, false, true},
      {Mode::kDelayLookahead, "delay-lookahead", DriverKind::kLookahead, true, false, true},
      {Mode::kSmithLookahead, "smith-lookahead", DriverKind::kLookahead, true, true, true},
      {Mode::kNoDelayStanley, "nodelay-stanley", DriverKind::kStanley, false, false, true},
      {Mode::kDelayStanley, "delay-stanley", DriverKind::kStanley, true, false, true},
      {Mode::kSmithStanley, "smith-stanley", DriverKind::kStanley, true, true, true},
      {Mode::kNoDelaySrpt, "nodelay-srpt", DriverKind::kReferencePose, false, false, true},
      {Mode::kDelaySrpt, "delay-srpt", DriverKind::kReferencePose, true, false, true},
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
