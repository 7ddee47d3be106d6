// Fuzzes a measured delay trace (delay.*.trace_file) as a run reads it: LoadDelayTrace, then a
// trace delay model replaying it, as PrepareRun builds one, for a few messages.
#include <cstdint>
#include <stdexcept>

#include "control/delay_model.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace control = teleopsim::control;
  control::DelayModelConfig config;
  config.kind = control::DelayKind::kTrace;
  try {
    config.trace = control::LoadDelayTrace(teleopsim::fuzz::WriteScratch("trace.txt", data, size));
    control::DelayModel model(config, 1);
    for (int i = 0; i < 4; ++i)
      model.Sample();
  } catch (const std::runtime_error&) {
    // a malformed or negative trace: the message names the file and line
  } catch (const std::invalid_argument&) {
    // an empty trace: the model refuses it
  }
  return 0;
}
