#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "render/image.h"

namespace teleopsim::render {

// Golden-image comparison: a pixel differs when any channel differs by more than the channel
// tolerance; the images match when the differing pixels are at most the given fraction.
struct CompareTolerance {
  int channel_tolerance = 0;            // largest accepted channel difference, 0-255
  double max_differing_fraction = 0.0;  // accepted share of differing pixels, 0-1
};

struct CompareResult {
  bool same_size = false;
  std::int64_t differing_pixels = 0;
  double differing_fraction = 0.0;  // of all pixels, 1 when the sizes differ
  int max_channel_difference = 0;   // over all pixels and channels
  bool matches = false;

  std::string Summary() const;
};

CompareResult CompareImages(const Image& actual, const Image& expected,
                            const CompareTolerance& tolerance);

// |actual - expected| per colour channel times `gain`, opaque; where only one image has a pixel
// (sizes differ) it is magenta.
Image DiffImage(const Image& actual, const Image& expected, int gain);

struct ComparisonFiles {
  std::filesystem::path actual;
  std::filesystem::path expected;
  std::filesystem::path diff;
};

// Writes <dir>/<name>.actual.png, <name>.expected.png and <name>.diff.png (gain as above).
ComparisonFiles WriteComparisonImages(const std::filesystem::path& dir, const std::string& name,
                                      const Image& actual, const Image& expected, int gain);

}  // namespace teleopsim::render
