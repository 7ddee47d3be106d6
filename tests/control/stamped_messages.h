#pragma once
// Messages that carry only a stamp (and a steering command), for the delay-channel tests.

#include "control/messages.h"

namespace teleopsim::control::test {

inline Command MakeCommand(double stamp, double road_wheel = 0.0) {
  Command c;
  c.stamp = stamp;
  c.road_wheel = road_wheel;
  return c;
}

inline StateFrame MakeFrame(double stamp) {
  StateFrame f;
  f.stamp = stamp;
  return f;
}

}  // namespace teleopsim::control::test
