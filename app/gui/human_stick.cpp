#include "app/gui/human_stick.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::app::gui {

double HumanStick::Update(const HumanControls& controls, double wall_s) {
  if (controls.axis && std::abs(*controls.axis) > kDeadZone) {
    // stick right is a right turn: negative u
    const double travel = (std::abs(*controls.axis) - kDeadZone) / (1.0 - kDeadZone);
    u_ = -std::copysign(std::min(travel, 1.0), *controls.axis);
    return u_;
  }
  const double step = kKeyRate_per_s * wall_s;
  const int held = (controls.left ? 1 : 0) - (controls.right ? 1 : 0);
  if (held != 0)
    u_ = std::clamp(u_ + held * step, -1.0, 1.0);
  else
    u_ = u_ > 0.0 ? std::max(0.0, u_ - step) : std::min(0.0, u_ + step);
  return u_;
}

}  // namespace teleopsim::app::gui
