// Exact probes of the scene elements the goldens' tolerance can lose: each cone, the wind
// arrow, the gust marker, the NMPC path and the steered front wheels. Each probe is the pixel
// under a world point computed from the scene and the style, chosen at least one pixel inside
// its element and clear of everything drawn over it, so no rasteriser tie-break decides it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "render/mesh_builder.h"
#include "render/scene_mesh.h"
#include "tests/render/render_fixture.h"

namespace teleopsim::render::test {
namespace {

// The 8-bit blend of a translucent colour over the road: llvmpipe rounds (src a + dst (1 - a))
// to the nearest level, Mix rounds the same sum in double: measured identical on llvmpipe and
// softpipe; one level covers a rasteriser that truncates instead.
constexpr int kBlendTolerance = 1;  // levels per channel

class RenderProbeTest : public RenderTest {
 protected:
  // A top camera showing `view_height_m` of ground vertically (the fixture's shows 24 m).
  static RenderConfig CloseTop(double view_height_m) {
    RenderConfig c = WithoutHud();
    c.cameras.top_view_height_m = view_height_m;
    return c;
  }
};

Point2 Lerp(const Point2& a, const Point2& b, double t) {
  return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
}

bool Near(Rgba a, Rgba b, int levels) {
  return std::abs(a.r - b.r) <= levels && std::abs(a.g - b.g) <= levels &&
         std::abs(a.b - b.b) <= levels;
}

// The shaded colours of a cone's 12 facets, as MeshBuilder::Cone shades them. They depend only
// on the cone's proportions, which BuildTrackMeshes keeps when it widens a cone for the camera.
std::vector<Rgba> ConeFacetColors(const SceneStyle& style) {
  constexpr int kSides = 12;
  const double r = style.cone_radius_m;
  const double h = style.cone_height_m;
  const double slant = std::hypot(r, h);
  std::vector<Rgba> colors;
  for (int i = 0; i < kSides; ++i) {
    const double a = 2.0 * std::numbers::pi * (i + 0.5) / kSides;
    colors.push_back(Shade(
        palette::kCone, SunShade({std::cos(a) * h / slant, std::sin(a) * h / slant, r / slant})));
  }
  return colors;
}

// The overview draws each cone at least min_cone_radius_px (2 px) across its radius: the pixel
// holding its apex lies inside it (a pixel centre is within 0.71 px of any point of its pixel)
// and shows one of its facets. Nothing else in the scene has these orange shades.
TEST_F(RenderProbeTest, EachConeShowsItsShadedColourAtItsApex) {
  const Image image = RenderScene(CameraMode::kOverview, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kOverview, WithoutHud());
  const SceneStyle style;
  ASSERT_GE(style.min_cone_radius_px, 2.0);
  const std::vector<Rgba> facets = ConeFacetColors(style);
  const TrackScene track = StadiumTrack();
  ASSERT_EQ(track.cones.size(), 4u);
  for (const Point2& cone : track.cones) {
    const auto p = camera.Project({cone.x, cone.y, 0.0});
    ASSERT_TRUE(p.has_value());
    const Rgba got = PixelAt(image, *p);
    EXPECT_NE(std::find(facets.begin(), facets.end(), got), facets.end())
        << "cone at " << cone.x << ", " << cone.y << ": pixel " << p->x << ", " << p->y << " is ("
        << int{got.r} << ", " << int{got.g} << ", " << int{got.b} << ")";
  }
}

// The gust marker is a translucent arrow gust_marker_length_m long centred on the gust. A third
// of the way from its tail is its shaft (the head takes at most 40 % at the tip end): at the
// stadium's gust that is 1 m from C's centreline, on plain mu 1 road, and the shaft is 0.9 m
// (5.8 overview pixels) wide.
TEST_F(RenderProbeTest, GustMarkerBlendsItsColourOverTheRoad) {
  const Image image = RenderScene(CameraMode::kOverview, WithoutHud());
  const Camera camera = CameraOf(CameraMode::kOverview, WithoutHud());
  const SceneStyle style;
  const GustMarker gust = StadiumTrack().gusts.at(0);
  const double half = style.gust_marker_length_m / 2.0;
  const Point2 tail{gust.center.x - half * gust.direction.x,
                    gust.center.y - half * gust.direction.y};
  const Point2 tip{gust.center.x + half * gust.direction.x,
                   gust.center.y + half * gust.direction.y};
  const Point2 probe = Lerp(tail, tip, 1.0 / 3.0);
  const auto p = camera.Project({probe.x, probe.y, 0.0});
  ASSERT_TRUE(p.has_value());
  const Rgba road = RoadColor(1.0);
  const Rgba expected = Mix(road, palette::kGust, palette::kGust.a / 255.0);
  const Rgba got = PixelAt(image, *p);
  EXPECT_TRUE(Near(got, expected, kBlendTolerance))
      << "(" << int{got.r} << ", " << int{got.g} << ", " << int{got.b} << ") expected ("
      << int{expected.r} << ", " << int{expected.g} << ", " << int{expected.b} << ")";
  EXPECT_FALSE(Near(got, road, kBlendTolerance)) << "the marker is not drawn";
}

// The wind arrow is wind_arrow_scale_s x the wind velocity long from its tail; a third of the
// way along is its shaft (0.25 m = 3.3 px wide here), on the grass north of straight A, clear
// of the car and the pose outlines (over 1 m away).
TEST_F(RenderProbeTest, WindArrowHasItsColourAlongItsShaft) {
  const RenderConfig config = CloseTop(12.0);  // 15 px per metre
  const Image image = RenderScene(CameraMode::kTop, config);
  const Camera camera = CameraOf(CameraMode::kTop, config);
  const FrameScene frame = StadiumFrame();
  ASSERT_EQ(frame.wind.size(), 1u);
  const WindArrow& w = frame.wind[0];
  const double k = config.style.wind_arrow_scale_s;
  const Point2 tip{w.position.x + k * w.velocity.x, w.position.y + k * w.velocity.y};
  const Point2 probe = Lerp(w.position, tip, 1.0 / 3.0);
  const auto p = camera.Project({probe.x, probe.y, 0.0});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(PixelAt(image, *p), palette::kWind) << "at pixel " << p->x << ", " << p->y;
}

// The middle of the NMPC path's segment from x = 16.5 to 17 m, beyond the reference outline's
// front edge (16.35 m) and the car: the 0.15 m line is 3.4 px wide at this zoom, so the probe
// pixel's centre is at least a pixel inside it.
TEST_F(RenderProbeTest, NmpcPathHasItsColourBetweenItsPoints) {
  const RenderConfig config = CloseTop(8.0);  // 22.5 px per metre
  const Image image = RenderScene(CameraMode::kTop, config);
  const Camera camera = CameraOf(CameraMode::kTop, config);
  const FrameScene frame = StadiumFrame();
  ASSERT_EQ(frame.nmpc_path.size(), 17u);
  const Point2 probe = Lerp(frame.nmpc_path[13], frame.nmpc_path[14], 0.5);
  ASSERT_GT(probe.x, frame.reference_pose->x + frame.car_dimensions.length_m / 2.0 + 0.3);
  const auto p = camera.Project({probe.x, probe.y, 0.0});
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(PixelAt(image, *p), palette::kNmpcPath) << "at pixel " << p->x << ", " << p->y;
}

// The car alone on straight A, front wheels turned 0.5 rad left. Seen from above the body
// (0.85 m high, 0.9 m half width) hides all of a wheel (0.66 m high) but what sticks out
// sideways. In each steered front wheel's own frame the point (0.25 m forward, 0.10 m out) lies
// inside that wheel (0.08 m from its end, 0.05 m from its side) and 0.21 m out from the wheel
// centre: 0.055 m beyond the side of a straight wheel. At 45 px per metre every margin is over
// 2 px. Behind the left wheel's centre (ahead of the right one's, the same point mirrored),
// 0.25 m along and 0.12 m out in the car's frame, a straight wheel shows (1.2 px beyond the
// body) and the steered one has turned away (0.07 m): road.
TEST_F(RenderProbeTest, FrontWheelsShowTheirSteeringAngle) {
  const RenderConfig config = CloseTop(4.0);  // 45 px per metre
  FrameScene frame;
  frame.car = StadiumFrame().car;
  frame.road_wheel_angle_rad = 0.5;
  const CarDimensions& d = frame.car_dimensions;
  Renderer renderer(&context_, config);
  renderer.SetTrack(StadiumTrack());
  renderer.Render(frame, CameraMode::kTop);
  const Image image = renderer.ReadPixels();
  const Camera camera = renderer.CameraFor(frame, CameraMode::kTop);

  const Rgba wheel_top = Shade(palette::kWheel, SunShade({0.0, 0.0, 1.0}));
  // the wheel centre's lateral offset as scene_mesh.cpp places it: the middle of the tyre
  // between track / 2 - tyre width / 2 and the body side plus its protrusion
  const double kTyreWidth_m = 0.24;
  const double kProtrusion_m = 0.06;
  const double lateral =
      (d.track_m / 2.0 - kTyreWidth_m / 2.0 +
       std::max(d.track_m / 2.0 + kTyreWidth_m / 2.0, d.width_m / 2.0 + kProtrusion_m)) /
      2.0;
  const Pose2& car = frame.car;
  // a point given in the car frame (forward, left) to a pixel
  const auto pixel = [&](double fwd, double left) {
    const double c = std::cos(car.yaw);
    const double s = std::sin(car.yaw);
    const auto p = camera.Project({car.x + fwd * c - left * s, car.y + fwd * s + left * c, 0.0});
    EXPECT_TRUE(p.has_value());
    return PixelAt(image, p.value_or(PixelPoint{}));
  };
  const double a = frame.road_wheel_angle_rad;
  for (const double side : {1.0, -1.0}) {  // left, right
    // (0.25, 0.10) in the steered wheel's frame, mirrored through its centre on the right
    const double u = side * 0.25;
    const double v = side * 0.10;
    const double fwd = d.wheelbase_m / 2.0 + u * std::cos(a) - v * std::sin(a);
    const double left = side * lateral + u * std::sin(a) + v * std::cos(a);
    EXPECT_EQ(pixel(fwd, left), wheel_top) << (side > 0 ? "left" : "right") << " front wheel";
    // where only a straight wheel is
    EXPECT_EQ(pixel(d.wheelbase_m / 2.0 - side * 0.25, side * (lateral + 0.12)), RoadColor(1.0))
        << (side > 0 ? "left" : "right") << " front wheel is not turned";
  }
}

}  // namespace
}  // namespace teleopsim::render::test
