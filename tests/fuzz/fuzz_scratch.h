#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace teleopsim::fuzz {

// The fuzz targets whose reader takes a path write each input into one scratch directory per
// process: mkdtemp under $TMPDIR (tools/fuzz points it at its own scratch directory), so two
// fuzzers, or a fuzzer and a replay test, never share a file. Removed when the process exits
// normally; a crashing process leaves it for tools/fuzz to remove with its own scratch.
std::filesystem::path ScratchDir();

// Writes `size` bytes to ScratchDir()/relative (parent directories created) and returns the path.
// Throws std::logic_error when it cannot: that is the harness failing, not the reader.
std::filesystem::path WriteScratch(std::string_view relative, const std::uint8_t* data,
                                   std::size_t size);

}  // namespace teleopsim::fuzz
