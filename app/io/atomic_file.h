#pragma once

#include <filesystem>
#include <string_view>

namespace teleopsim::app {

// Writes `content` to `path` through a temporary file in the same directory and a rename, so a
// reader (or an interrupted run) never sees a half-written file. Creates missing parent
// directories. Throws std::runtime_error naming the path on failure.
void WriteFileAtomic(const std::filesystem::path& path, std::string_view content);

// Creates `dir` and checks a file can be written there; throws with a clear message otherwise.
void RequireWritableDirectory(const std::filesystem::path& dir);

}  // namespace teleopsim::app
