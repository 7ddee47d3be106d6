#pragma once

#include <filesystem>

namespace teleopsim::app {

// The read-only data a binary needs at run time: assets/ (tracks, vehicles, scenarios, gains)
// and report.py. $TELEOPSIM_DATA_DIR if set, else <directory of this executable>/../share/
// teleopsim, so an installed tree (cmake --install, the .deb) still runs after it is moved;
// the build tree holds the same layout as links into the source tree. Throws
// std::runtime_error naming both places when neither holds assets/.
std::filesystem::path DataDir();

// DataDir()/assets with links resolved (in the build tree: the source tree's assets/).
std::filesystem::path AssetDir();

// DataDir()/report.py with links resolved.
std::filesystem::path ReportScript();

}  // namespace teleopsim::app
