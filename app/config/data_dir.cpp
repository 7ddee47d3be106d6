#include "app/config/data_dir.h"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace teleopsim::app {

namespace fs = std::filesystem;

namespace {

fs::path ExecutableDir() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  if (error)
    throw std::runtime_error("cannot locate this executable (/proc/self/exe): " + error.message());
  return exe.parent_path();
}

}  // namespace

fs::path DataDir() {
  if (const char* env = std::getenv("TELEOPSIM_DATA_DIR"); env != nullptr && *env != '\0') {
    const fs::path dir = fs::absolute(env).lexically_normal();
    if (!fs::is_directory(dir / "assets")) {
      throw std::runtime_error("TELEOPSIM_DATA_DIR='" + dir.string() +
                               "' holds no assets/ directory (it should be an installed "
                               "share/teleopsim)");
    }
    return dir;
  }
  const fs::path dir = (ExecutableDir() / "../share/teleopsim").lexically_normal();
  if (!fs::is_directory(dir / "assets")) {
    throw std::runtime_error("teleopsim's data directory '" + dir.string() +
                             "' holds no assets/: reinstall, or set TELEOPSIM_DATA_DIR to a "
                             "share/teleopsim directory");
  }
  return dir;
}

fs::path AssetDir() {
  return fs::weakly_canonical(DataDir() / "assets");
}

fs::path ReportScript() {
  return fs::weakly_canonical(DataDir() / "report.py");
}

}  // namespace teleopsim::app
