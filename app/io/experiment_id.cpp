#include "app/io/experiment_id.h"

#include "app/io/content_hash.h"
#include "app/io/version.h"

namespace teleopsim::app {

std::string ExperimentId(const Config& config) {
  std::string description =
      "teleopsim " + std::string(Version()) + " " + std::string(Revision()) + "\n";
  description += config.Canonical([](const std::filesystem::path& file) {
    if (file.empty())
      return std::string("none");
    // a pipe or FIFO can be read once, by the run: it is known by its name only
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec))
      return "stream:" + file.string();
    return "sha256:" + Sha256OfFile(file);
  });
  return Sha256Hex(description);
}

}  // namespace teleopsim::app
