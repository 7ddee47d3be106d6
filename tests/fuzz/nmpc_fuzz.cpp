// Fuzzes an SRPT run's nmpc.csv as `teleopsim render` and the GUI's replay read it back
// (ParseNmpc, behind RecordedRun::Read): solve times, grip estimates and predicted paths.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/io/timeseries_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    teleopsim::app::ParseNmpc(std::string(reinterpret_cast<const char*>(data), size), "nmpc.csv");
  } catch (const std::runtime_error&) {
    // a malformed file: the message names the line and the column
  }
  return 0;
}
