#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "tests/render/test_scene.h"

namespace teleopsim::render::test {

// Small deterministic frames: 320x180, MSAA off, fixed cameras.
class RenderTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 320;
  static constexpr int kHeight = 180;

  static RenderConfig TestConfig() {
    RenderConfig c;
    c.width = kWidth;
    c.height = kHeight;
    c.msaa_samples = 0;
    c.cameras.top_view_height_m = 24.0;
    return c;
  }

  Image RenderScene(CameraMode mode, const RenderConfig& config = TestConfig(),
                    const FrameScene& frame = StadiumFrame()) {
    Renderer renderer(&context_, config);
    renderer.SetTrack(StadiumTrack());
    renderer.Render(frame, mode);
    return renderer.ReadPixels();
  }

  static RenderConfig WithoutHud() {
    RenderConfig c = TestConfig();
    c.hud.show_panel = false;
    c.hud.show_legend = false;
    c.hud.show_region_labels = false;
    return c;
  }

  // the region letters without the HUD windows
  static RenderConfig SceneOnly() {
    RenderConfig c = TestConfig();
    c.hud.show_panel = false;
    c.hud.show_legend = false;
    return c;
  }

  Camera CameraOf(CameraMode mode, const RenderConfig& config = TestConfig()) {
    Renderer renderer(&context_, config);
    renderer.SetTrack(StadiumTrack());
    return renderer.CameraFor(StadiumFrame(), mode);
  }

  static Rgba PixelAt(const Image& image, const PixelPoint& p) {
    return image.at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
  }

  static std::size_t DistinctColors(const Image& image) {
    std::set<std::uint32_t> colors;
    for (std::size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
      colors.insert(static_cast<std::uint32_t>(image.rgba[i]) << 16 |
                    static_cast<std::uint32_t>(image.rgba[i + 1]) << 8 | image.rgba[i + 2]);
    }
    return colors.size();
  }

  OsMesaContext context_{kWidth, kHeight};
};

}  // namespace teleopsim::render::test
