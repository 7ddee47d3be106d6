// Properties of rendered frames that hold whatever the goldens say.
#include <gtest/gtest.h>
#include <imgui.h>

#include "render/camera.h"
#include "render/png_sink.h"
#include "tests/render/render_fixture.h"

namespace teleopsim::render::test {
namespace {

// The stadium frame shows sky, grass, three road tints, markings, cones, the shaded car, five
// overlay colours and text: far more than this many distinct colours on any camera.
constexpr std::size_t kMinDistinctColors = 12;

std::size_t CountDifferent(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      n += a.at(x, y) == b.at(x, y) ? 0 : 1;
    }
  }
  return n;
}

TEST_F(RenderTest, EveryCameraRendersAFrameThatIsNotBlank) {
  for (CameraMode mode : {CameraMode::kChase, CameraMode::kTop, CameraMode::kOverview}) {
    const Image image = RenderScene(mode);
    ASSERT_EQ(image.width, kWidth);
    ASSERT_EQ(image.height, kHeight);
    EXPECT_GE(DistinctColors(image), kMinDistinctColors) << CameraModeName(mode);
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
      ASSERT_EQ(image.rgba[i], 255) << "framebuffer must stay opaque";
    }
  }
}

TEST_F(RenderTest, CamerasShowDifferentViews) {
  const Image chase = RenderScene(CameraMode::kChase, WithoutHud());
  const Image top = RenderScene(CameraMode::kTop, WithoutHud());
  const Image overview = RenderScene(CameraMode::kOverview, WithoutHud());
  const std::size_t quarter = static_cast<std::size_t>(kWidth) * kHeight / 4;
  EXPECT_GT(CountDifferent(chase, top, 0, 0, kWidth, kHeight), quarter);
  EXPECT_GT(CountDifferent(top, overview, 0, 0, kWidth, kHeight), quarter);
  EXPECT_GT(CountDifferent(chase, overview, 0, 0, kWidth, kHeight), quarter);
}

TEST_F(RenderTest, ChaseCameraLooksAlongTheCar) {
  const Camera camera = CameraOf(CameraMode::kChase);
  const FrameScene frame = StadiumFrame();
  const auto car = camera.Project({frame.car.x, frame.car.y, 0.0});
  const auto ahead = camera.Project({frame.car.x + 20.0 * std::cos(frame.car.yaw),
                                     frame.car.y + 20.0 * std::sin(frame.car.yaw), 0.0});
  ASSERT_TRUE(car && ahead);
  EXPECT_NEAR(car->x, kWidth / 2.0, 1e-6);
  EXPECT_NEAR(ahead->x, kWidth / 2.0, 1e-6);
  EXPECT_GT(car->y, kHeight / 2.0);  // the car in the lower half
  EXPECT_LT(ahead->y, car->y);       // the road ahead above it
  const auto behind = camera.Project({frame.car.x - 20.0 * std::cos(frame.car.yaw),
                                      frame.car.y - 20.0 * std::sin(frame.car.yaw), 0.0});
  EXPECT_FALSE(behind.has_value());  // behind the eye
}

// The telemetry bar across the top holds light text on its dark panel.
TEST_F(RenderTest, HudTextRegionIsNotEmpty) {
  const Image with = RenderScene(CameraMode::kOverview);
  const Image without = RenderScene(CameraMode::kOverview, WithoutHud());
  const int bar_height = 14;  // first text line of the bar
  EXPECT_GT(CountDifferent(with, without, 0, 0, kWidth, bar_height), kWidth * bar_height / 2);
  int light = 0;
  for (int y = 0; y < bar_height; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Rgba c = with.at(x, y);
      light += c.r > 200 && c.g > 200 && c.b > 200 ? 1 : 0;
    }
  }
  EXPECT_GT(light, 100) << "glyph pixels in the telemetry bar";
}

// SRPT frames carry the grip estimate: one more telemetry item, nothing else changes.
TEST_F(RenderTest, TheGripEstimateIsAnExtraTelemetryItem) {
  Renderer renderer(&context_, TestConfig());
  renderer.SetTrack(StadiumTrack());
  FrameScene frame = StadiumFrame();
  renderer.Render(frame, CameraMode::kOverview);
  const Image without = renderer.ReadPixels();
  frame.hud.lateral_capacity_mps2 = 2.9;
  renderer.Render(frame, CameraMode::kOverview);
  const Image with = renderer.ReadPixels();
  const int bar_bottom = kHeight / 2;  // the bar: at this width its items wrap onto 4-5 lines
  EXPECT_GT(CountDifferent(with, without, 0, 0, kWidth, bar_bottom), 20u);
  EXPECT_EQ(CountDifferent(with, without, 0, bar_bottom, kWidth, kHeight), 0u);
}

TEST_F(RenderTest, RegionLettersAreDrawnAtTheirAnchors) {
  RenderConfig labels_only = WithoutHud();
  labels_only.hud.show_region_labels = true;
  const Image with = RenderScene(CameraMode::kOverview, labels_only);
  const Image without = RenderScene(CameraMode::kOverview, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kOverview, labels_only);
  for (const RegionLabel& r : StadiumTrack().regions) {
    const auto p = camera.Project({r.anchor.x, r.anchor.y, 0.0});
    ASSERT_TRUE(p.has_value());
    const int x = static_cast<int>(p->x);
    const int y = static_cast<int>(p->y);
    EXPECT_GT(CountDifferent(with, without, x - 8, y - 10, x + 8, y + 10), 20u) << r.name;
  }
}

// A frame depends only on its inputs, not on what was drawn before.
TEST_F(RenderTest, FramesAreReproducibleAndIndependentOfHistory) {
  Renderer renderer(&context_, TestConfig());
  renderer.SetTrack(StadiumTrack());
  const FrameScene frame = StadiumFrame();
  renderer.Render(frame, CameraMode::kChase);
  const Image first = renderer.ReadPixels();
  FrameScene other = frame;
  other.car = {30.0, 10.0, 1.5};
  other.hud.mode = "nodelay-lookahead";
  other.hud.cte_history_m.assign(10, 2.5F);
  renderer.Render(other, CameraMode::kTop);
  renderer.Render(frame, CameraMode::kChase);
  const Image again = renderer.ReadPixels();
  EXPECT_EQ(first.rgba, again.rgba);
  EXPECT_EQ(first.rgba, RenderScene(CameraMode::kChase).rgba);
}

// Readback is flipped to row 0 = top: in the north-up overview the car (on the south straight)
// is in the lower half, and a PNG round trip keeps that.
TEST_F(RenderTest, TopRowOfTheImageIsTheTopOfTheScene) {
  const Image image = RenderScene(CameraMode::kOverview, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kOverview, WithoutHud());
  const FrameScene frame = StadiumFrame();
  const auto p = camera.Project({frame.car.x, frame.car.y, 1.4});
  ASSERT_TRUE(p.has_value());
  ASSERT_GT(p->y, kHeight / 2.0);
  const Rgba roof = Shade(palette::kCarCabin, SunShade({0.0, 0.0, 1.0}));
  EXPECT_EQ(PixelAt(image, *p), roof);
  EXPECT_NE(PixelAt(image, {p->x, kHeight - p->y}), roof);

  const std::filesystem::path png =
      std::filesystem::path(TELEOPSIM_RENDER_ARTIFACT_DIR) / "row_order.png";
  WritePng(png, image);
  EXPECT_EQ(PixelAt(ReadPng(png), *p), roof);
}

TEST_F(RenderTest, MsaaFrameRendersCloseToTheAliasedOne) {
  RenderConfig config = WithoutHud();
  config.msaa_samples = 4;
  const Image smooth = RenderScene(CameraMode::kChase, config);
  const Image aliased = RenderScene(CameraMode::kChase, WithoutHud());
  EXPECT_GE(DistinctColors(smooth), DistinctColors(aliased));  // edges gain blended colours
  const std::size_t differing = CountDifferent(smooth, aliased, 0, 0, kWidth, kHeight);
  EXPECT_GT(differing, 0u);
  EXPECT_LT(differing, static_cast<std::size_t>(kWidth) * kHeight / 4);  // only edges change
}

// A default frame on an empty track: no overlays, no legend, nothing to trip over.
TEST_F(RenderTest, EmptySceneRendersSkyAndGround) {
  Renderer renderer(&context_, WithoutHud());
  renderer.Render(FrameScene{}, CameraMode::kChase);
  const Image image = renderer.ReadPixels();
  EXPECT_EQ(image.at(kWidth / 2, kHeight - 1), palette::kGround);
  EXPECT_EQ(image.at(kWidth / 2, kHeight / 4), palette::kSky);
}

// The renderer's own ImGui context never leaks into the caller's (the GUI has its own).
TEST_F(RenderTest, CallersImGuiContextIsKept) {
  ASSERT_EQ(ImGui::GetCurrentContext(), nullptr);
  {
    Renderer renderer(&context_, TestConfig());
    EXPECT_EQ(ImGui::GetCurrentContext(), nullptr);
    renderer.Render(StadiumFrame(), CameraMode::kTop);
    EXPECT_EQ(ImGui::GetCurrentContext(), nullptr);
  }
  EXPECT_EQ(ImGui::GetCurrentContext(), nullptr);
}

TEST(CameraMode, NamesRoundTrip) {
  for (CameraMode mode : {CameraMode::kChase, CameraMode::kTop, CameraMode::kOverview}) {
    EXPECT_EQ(ParseCameraMode(CameraModeName(mode)), mode);
  }
  EXPECT_FALSE(ParseCameraMode("fisheye").has_value());
}

}  // namespace
}  // namespace teleopsim::render::test
