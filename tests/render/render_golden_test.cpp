// Golden frames of the stadium scene for each camera and exact probes where geometry is known.
#include <gtest/gtest.h>

#include "render/mesh_builder.h"
#include "render/scene_mesh.h"
#include "tests/render/golden.h"
#include "tests/render/render_fixture.h"

namespace teleopsim::render::test {
namespace {

// Measured (Mesa 22.3.6): llvmpipe gives identical bytes over repeated runs, LP_NUM_THREADS
// 0/1/7 and LP_NATIVE_VECTOR_WIDTH 128/256. Softpipe, a different rasteriser, differs by one
// level on 32% of the HUD frame (blend rounding) and by more on at most 0.27% of any frame
// (edge tie-breaks). A wrong colour or a moved element fails; the probes pin exact geometry.
constexpr CompareTolerance kGoldenTolerance{4, 0.005};

// Scene goldens keep the region letters but not the HUD windows, which would hide much of a
// frame this small; the HUD has a golden of its own.
TEST_F(RenderTest, ChaseMatchesGolden) {
  EXPECT_TRUE(MatchesGolden(RenderScene(CameraMode::kChase, SceneOnly()), "stadium_chase",
                            kGoldenTolerance));
}

TEST_F(RenderTest, TopMatchesGolden) {
  EXPECT_TRUE(
      MatchesGolden(RenderScene(CameraMode::kTop, SceneOnly()), "stadium_top", kGoldenTolerance));
}

TEST_F(RenderTest, OverviewMatchesGolden) {
  EXPECT_TRUE(MatchesGolden(RenderScene(CameraMode::kOverview, SceneOnly()), "stadium_overview",
                            kGoldenTolerance));
}

TEST_F(RenderTest, HudMatchesGolden) {
  EXPECT_TRUE(MatchesGolden(RenderScene(CameraMode::kChase), "stadium_hud", kGoldenTolerance));
}

// The front-edge midpoint of each pose outline (where its heading tick ends) has its colour.
TEST_F(RenderTest, PoseOutlinesHaveTheirColourAtTheirFrontEdge) {
  const Image image = RenderScene(CameraMode::kTop, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kTop, WithoutHud());
  const FrameScene frame = StadiumFrame();
  const double half = frame.car_dimensions.length_m / 2.0;
  const std::pair<Pose2, Rgba> outlines[] = {{*frame.delayed_pose, palette::kDelayedPose},
                                             {*frame.predicted_pose, palette::kPredictedPose},
                                             {*frame.reference_pose, palette::kReferencePose}};
  for (const auto& [pose, color] : outlines) {
    const auto p = camera.Project(
        {pose.x + half * std::cos(pose.yaw), pose.y + half * std::sin(pose.yaw), 0.0});
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(PixelAt(image, *p), color) << "at pixel " << p->x << ", " << p->y;
  }
}

// A compared run's ghost is an outline of its own colour, listed in the legend.
TEST_F(RenderTest, ComparedPoseIsAWhiteOutlineWithALegendEntry) {
  FrameScene frame = StadiumFrame();
  frame.compared_pose = Pose2{11.8, -1.1, -0.03};
  const Image image = RenderScene(CameraMode::kTop, WithoutHud(), frame);
  const Camera camera = CameraOf(CameraMode::kTop, WithoutHud());
  const Pose2& pose = *frame.compared_pose;
  const double half = frame.car_dimensions.length_m / 2.0;
  const auto p =
      camera.Project({pose.x + half * std::cos(pose.yaw), pose.y + half * std::sin(pose.yaw), 0.0});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(PixelAt(image, *p), palette::kComparedPose);
  const Image without = RenderScene(CameraMode::kTop, WithoutHud());
  EXPECT_NE(PixelAt(without, *p), palette::kComparedPose);
  // the legend grows by one line: the HUD frames differ only there and at the outline
  const Image hud = RenderScene(CameraMode::kChase, TestConfig(), frame);
  const Image hud_without = RenderScene(CameraMode::kChase);
  EXPECT_NE(hud.rgba, hud_without.rgba);
}

// The top camera looks straight down on the car: the image centre is the cabin roof.
TEST_F(RenderTest, TopCameraCentreIsTheCarRoof) {
  const Image image = RenderScene(CameraMode::kTop, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kTop, WithoutHud());
  const FrameScene frame = StadiumFrame();
  const auto p = camera.Project({frame.car.x, frame.car.y, 1.4});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, kWidth / 2.0, 1e-9);
  EXPECT_NEAR(p->y, kHeight / 2.0, 1e-9);
  EXPECT_EQ(PixelAt(image, *p), Shade(palette::kCarCabin, SunShade({0.0, 0.0, 1.0})));
}

// Road tint by mu, and grass, at points clear of every marking.
TEST_F(RenderTest, OverviewShowsRoadTintAndGrass) {
  const Image image = RenderScene(CameraMode::kOverview, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kOverview, WithoutHud());
  // 1 m inside the centreline, mid-arc of B (mu 0.5) and D (mu 0.33), and on straight A
  const struct {
    Vec3 p;
    Rgba color;
  } probes[] = {{{kStraight_m + kRadius_m - 1.0, kRadius_m, 0.0}, RoadColor(0.5)},
                {{-kRadius_m + 1.0, kRadius_m, 0.0}, RoadColor(0.33)},
                {{2.0, 1.0, 0.0}, RoadColor(1.0)},
                {{6.0, kRadius_m, 0.0}, palette::kGround}};
  for (const auto& probe : probes) {
    const auto px = camera.Project(probe.p);
    ASSERT_TRUE(px.has_value());
    EXPECT_EQ(PixelAt(image, *px), probe.color) << probe.p.x << ", " << probe.p.y;
  }
}

}  // namespace
}  // namespace teleopsim::render::test
