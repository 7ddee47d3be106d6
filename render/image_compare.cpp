#include "render/image_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "render/png_sink.h"

namespace teleopsim::render {

std::string CompareResult::Summary() const {
  if (!same_size) {
    return "image sizes differ";
  }
  char text[160];
  std::snprintf(
      text, sizeof(text), "%lld pixels differ (%.4f%% of the image), largest channel difference %d",
      static_cast<long long>(differing_pixels), 100.0 * differing_fraction, max_channel_difference);
  return text;
}

CompareResult CompareImages(const Image& actual, const Image& expected,
                            const CompareTolerance& tolerance) {
  CompareResult r;
  r.same_size = actual.width == expected.width && actual.height == expected.height &&
                actual.rgba.size() == expected.rgba.size();
  if (!r.same_size) {
    r.differing_fraction = 1.0;
    return r;
  }
  const std::size_t pixels = actual.rgba.size() / 4;
  for (std::size_t i = 0; i < pixels; ++i) {
    int worst = 0;
    for (std::size_t c = 0; c < 4; ++c) {
      worst = std::max(worst, std::abs(actual.rgba[4 * i + c] - expected.rgba[4 * i + c]));
    }
    r.max_channel_difference = std::max(r.max_channel_difference, worst);
    if (worst > tolerance.channel_tolerance) {
      ++r.differing_pixels;
    }
  }
  r.differing_fraction =
      pixels == 0 ? 0.0 : static_cast<double>(r.differing_pixels) / static_cast<double>(pixels);
  r.matches = r.differing_fraction <= tolerance.max_differing_fraction;
  return r;
}

Image DiffImage(const Image& actual, const Image& expected, int gain) {
  Image diff(std::max(actual.width, expected.width), std::max(actual.height, expected.height));
  for (int y = 0; y < diff.height; ++y) {
    for (int x = 0; x < diff.width; ++x) {
      const bool in_a = x < actual.width && y < actual.height;
      const bool in_e = x < expected.width && y < expected.height;
      if (!in_a || !in_e) {
        diff.set(x, y, {255, 0, 255, 255});
        continue;
      }
      const Rgba a = actual.at(x, y);
      const Rgba e = expected.at(x, y);
      const auto amp = [gain](std::uint8_t p, std::uint8_t q) {
        return static_cast<std::uint8_t>(std::min(255, std::abs(p - q) * gain));
      };
      diff.set(x, y, {amp(a.r, e.r), amp(a.g, e.g), amp(a.b, e.b), 255});
    }
  }
  return diff;
}

ComparisonFiles WriteComparisonImages(const std::filesystem::path& dir, const std::string& name,
                                      const Image& actual, const Image& expected, int gain) {
  ComparisonFiles files{dir / (name + ".actual.png"), dir / (name + ".expected.png"),
                        dir / (name + ".diff.png")};
  WritePng(files.actual, actual);
  if (expected.width > 0 && expected.height > 0) {
    WritePng(files.expected, expected);
    WritePng(files.diff, DiffImage(actual, expected, gain));
  }
  return files;
}

}  // namespace teleopsim::render
