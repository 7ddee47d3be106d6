#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/palette.h"

namespace teleopsim::render {

// The largest frame drawn (8K UHD): a frame is held several times over (the GL buffer, the
// readback, the encoder pipe), ~130 MB each at this size, so a typo like 100000x100000 (40 GB)
// fails with a message instead of exhausting memory.
inline constexpr int kMaxImageWidth = 7680;
inline constexpr int kMaxImageHeight = 4320;

// An RGBA8 image, row-major, row 0 at the top (the way images are viewed and stored; OpenGL's
// readback is bottom-up and is flipped when read).
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + x) * 4;
  }
  Rgba at(int x, int y) const {
    const std::uint8_t* p = rgba.data() + offset(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
  void set(int x, int y, Rgba c) {
    std::uint8_t* p = rgba.data() + offset(x, y);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = c.a;
  }
};

}  // namespace teleopsim::render
