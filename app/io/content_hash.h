#pragma once
// SHA-256 (OpenSSL's libcrypto) of bytes and of files: what proves that a run directory is whole
// and that a resumed sweep cell is the same experiment (docs/design.md section 8.4).

#include <filesystem>
#include <string>
#include <string_view>

namespace teleopsim::app {

// 64 lowercase hex digits.
std::string Sha256Hex(std::string_view bytes);

// The file's digest, read in chunks; throws std::runtime_error naming the file and the reason.
std::string Sha256OfFile(const std::filesystem::path& file);

}  // namespace teleopsim::app
