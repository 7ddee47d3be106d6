#include "app/sim/run_settings.h"

namespace teleopsim::app {

const std::vector<ModeInfo>& Modes() {
  using enum DriverKind;
  static const std::vector<ModeInfo> modes = {
      {.name = "nodelay-lookahead", .driver = kLookahead},
      {.name = "delay-lookahead", .driver = kLookahead, .delayed = true},
      {.name = "smith-lookahead", .driver = kLookahead, .delayed = true, .smith = true},
      {.name = "nodelay-stanley", .driver = kStanley},
      {.name = "delay-stanley", .driver = kStanley, .delayed = true},
      {.name = "smith-stanley", .driver = kStanley, .delayed = true, .smith = true},
      {.name = "nodelay-srpt", .driver = kReferencePose},
      {.name = "delay-srpt", .driver = kReferencePose, .delayed = true},
      // a person places the reference pose (paper eq. 6)
      {.name = "human-srpt", .driver = kReferencePose, .delayed = true, .human = true},
      // a person steers directly; in human-smith shown the Smith-predicted pose as well
      {.name = "human-direct", .driver = kHumanSteering, .delayed = true, .human = true},
      {.name = "human-smith",
       .driver = kHumanSteering,
       .delayed = true,
       .smith = true,
       .human = true},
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

std::string ModeNames() {
  std::string out;
  for (const ModeInfo& m : Modes())
    out += std::string(out.empty() ? "" : ", ") + m.name;
  return out;
}

}  // namespace teleopsim::app
