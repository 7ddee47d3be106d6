#pragma once

#include <filesystem>

#include "render/image.h"

namespace teleopsim::render {

// Writes `image` (row 0 at the top) as an RGBA PNG through a temporary file in the same
// directory and a rename, so a reader never sees half a file. Creates missing parent
// directories. Throws std::runtime_error naming the path on failure.
void WritePng(const std::filesystem::path& path, const Image& image);

// Reads a PNG as RGBA8, row 0 at the top. Throws std::runtime_error naming the path when the
// file is missing or not an image.
Image ReadPng(const std::filesystem::path& path);

}  // namespace teleopsim::render
