#pragma once

#include <optional>

namespace teleopsim::app::gui {

// What the keyboard and a gamepad give in one display frame.
struct HumanControls {
  bool left = false;   // a steer-left key is held (Left arrow or A)
  bool right = false;  // a steer-right key is held (Right arrow or D)
  std::optional<double> axis =
      std::nullopt;  // gamepad left stick x in [-1, 1], right positive, if connected
};

// The person's steering value u in [-1, 1], left positive, updated once per display frame in
// wall-clock time (the person's time, whatever the simulation rate). Keys move u at kKeyRate and
// it springs back to the centre at the same rate when both are released, like a self-centring
// wheel; a gamepad stick outside its dead zone sets u directly.
class HumanStick {
 public:
  static constexpr double kKeyRate_per_s = 2.0;  // full lock in 0.5 s
  static constexpr double kDeadZone = 0.08;      // stick travel ignored around the centre

  double Update(const HumanControls& controls, double wall_s);
  double value() const { return u_; }
  void Reset() { u_ = 0.0; }

 private:
  double u_ = 0.0;
};

}  // namespace teleopsim::app::gui
