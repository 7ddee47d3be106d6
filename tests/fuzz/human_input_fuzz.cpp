// Fuzzes a human drive's human_input.csv as `teleopsim run --human-input FILE` replays it: the
// parse, then the steering looked up as the operator ticks would, before, inside and after it.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/io/human_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const teleopsim::app::RecordedHumanInput input = teleopsim::app::RecordedHumanInput::Parse(
        std::string(reinterpret_cast<const char*>(data), size), "human_input.csv");
    const teleopsim::app::HumanSteer steer = input.AsSteer();
    for (const double t : {-1.0, 0.0, 1.0 / 30.0, 1.0, 1e9})
      steer(t);
  } catch (const std::runtime_error&) {
    // a malformed row, a value outside [-1, 1], times that go backwards
  }
  return 0;
}
