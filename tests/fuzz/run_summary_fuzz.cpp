// Fuzzes a run directory's summary.json as `teleopsim compare` and the GUI's "Compare runs" read
// it (ReadRunSummary), then the comparison table and CSV of that run beside itself.
#include <cstdint>
#include <stdexcept>

#include "app/io/run_comparison.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace app = teleopsim::app;
  const std::filesystem::path file = teleopsim::fuzz::WriteScratch("run/summary.json", data, size);
  try {
    const app::RunSummary run = app::ReadRunSummary(file.parent_path());
    app::RunLabel(run);
    app::ComparisonTable({run, run});
    app::ComparisonCsv({run, run});
  } catch (const std::runtime_error&) {
    // a malformed summary: the message names the file and what is wrong
  }
  return 0;
}
