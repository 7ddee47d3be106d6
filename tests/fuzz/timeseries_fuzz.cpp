// Fuzzes a run's timeseries.csv as `teleopsim render` and the GUI's replay read it back
// (ParseTimeseries, behind RecordedRun::Read).
#include <cstdint>
#include <stdexcept>
#include <string>

#include "app/io/timeseries_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    teleopsim::app::ParseTimeseries(std::string(reinterpret_cast<const char*>(data), size),
                                    "timeseries.csv");
  } catch (const std::runtime_error&) {
    // a malformed file: the message names the line and the column
  }
  return 0;
}
