// Fuzzes a run directory's summary.json as `teleopsim compare` and the GUI's "Compare runs" read
// it (ReadRunSummary), then the comparison table and CSV of that run beside itself. The input is
// made a complete run directory first (RunDirectoryWriter: its manifest), else the manifest
// check would refuse every input before the summary is parsed.
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "app/io/atomic_file.h"
#include "app/io/run_comparison.h"
#include "app/io/run_directory.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace app = teleopsim::app;
  const std::filesystem::path dir = teleopsim::fuzz::ScratchDir() / "run";
  {
    app::RunDirectoryWriter writer(dir);
    app::WriteFileAtomic(writer.staging() / "summary.json",
                         std::string_view(reinterpret_cast<const char*>(data), size));
    writer.Commit("fuzz");
  }
  try {
    const app::RunSummary run = app::ReadRunSummary(dir);
    app::RunLabel(run);
    app::ComparisonTable({run, run});
    app::ComparisonCsv({run, run});
  } catch (const std::runtime_error&) {
    // a malformed summary: the message names the file and what is wrong
  }
  return 0;
}
