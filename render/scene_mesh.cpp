#include "render/scene_mesh.h"

#include <algorithm>
#include <cmath>

namespace teleopsim::render {
namespace {

// car body proportions (typical hatchback): the solid is a sketch, only its footprint is data
constexpr double kBodyClearance_m = 0.30;
constexpr double kBodyHeight_m = 0.55;
constexpr double kCabinHeight_m = 0.50;
constexpr double kCabinLengthFraction = 0.50;
constexpr double kCabinWidthFraction = 0.86;
constexpr double kCabinRearShiftFraction = 0.08;  // cabin sits behind the middle, shows heading
constexpr double kWheelRadius_m = 0.33;
constexpr double kWheelWidth_m = 0.24;
constexpr double kWheelProtrusion_m = 0.06;  // beyond the body side so that steering is visible
// low-mu tint saturates at this friction coefficient
constexpr double kLowestTintMu = 0.3;

double LineWidth(double width_m, const SceneStyle& style, const Camera& camera) {
  return std::max(width_m, style.min_line_px * camera.metres_per_pixel);
}

void AddCar(const FrameScene& frame, MeshBuilder* solid) {
  const CarDimensions& d = frame.car_dimensions;
  const Pose2& p = frame.car;
  const double cy = std::cos(p.yaw);
  const double sy = std::sin(p.yaw);
  // body-frame (forward, left) to world
  const auto at = [&](double fwd, double left, double z) {
    return Vec3{p.x + fwd * cy - left * sy, p.y + fwd * sy + left * cy, z};
  };
  solid->Box(at(0.0, 0.0, kBodyClearance_m), p.yaw, d.length_m, d.width_m, kBodyHeight_m,
             palette::kCarBody);
  solid->Box(at(-kCabinRearShiftFraction * d.length_m, 0.0, kBodyClearance_m + kBodyHeight_m),
             p.yaw, kCabinLengthFraction * d.length_m, kCabinWidthFraction * d.width_m,
             kCabinHeight_m, palette::kCarCabin);
  const double inner = d.track_m / 2.0 - kWheelWidth_m / 2.0;
  const double outer =
      std::max(d.track_m / 2.0 + kWheelWidth_m / 2.0, d.width_m / 2.0 + kWheelProtrusion_m);
  const double lateral = (inner + outer) / 2.0;
  for (const double fwd : {d.wheelbase_m / 2.0, -d.wheelbase_m / 2.0}) {
    const double yaw = fwd > 0.0 ? p.yaw + frame.road_wheel_angle_rad : p.yaw;
    for (const double side : {1.0, -1.0}) {
      solid->Box(at(fwd, side * lateral, 0.0), yaw, 2.0 * kWheelRadius_m, outer - inner,
                 2.0 * kWheelRadius_m, palette::kWheel);
    }
  }
}

}  // namespace

Rgba RoadColor(double mu) {
  const double t = std::clamp((1.0 - mu) / (1.0 - kLowestTintMu), 0.0, 1.0);
  return Mix(palette::kRoadHighMu, palette::kRoadLowMu, t);
}

void BuildTrackMeshes(const TrackScene& track, const SceneStyle& style, const Camera& camera,
                      SceneMeshes* out) {
  const Bounds2 b = SceneBounds(track);
  const double m = style.ground_margin_m;
  out->ground.Quad({b.min_x - m, b.min_y - m, 0.0}, {b.max_x + m, b.min_y - m, 0.0},
                   {b.max_x + m, b.max_y + m, 0.0}, {b.min_x - m, b.max_y + m, 0.0},
                   palette::kGround);

  std::vector<Rgba> tint(track.centerline.size(), RoadColor(1.0));
  for (std::size_t i = 0; i < tint.size() && i < track.mu.size(); ++i) {
    tint[i] = RoadColor(track.mu[i]);
  }
  out->ground.Ribbon(track.left_edge, track.right_edge, tint, 0.0);
  const double edge = LineWidth(style.edge_width_m, style, camera);
  out->ground.Polyline(track.left_edge, edge, 0.0, palette::kEdge);
  out->ground.Polyline(track.right_edge, edge, 0.0, palette::kEdge);
  out->ground.DashedPolyline(track.centerline, LineWidth(style.centerline_width_m, style, camera),
                             style.dash_length_m, style.dash_gap_m, 0.0, palette::kCenterline);

  for (const GustMarker& g : track.gusts) {
    const double half = style.gust_marker_length_m / 2.0;
    out->ground.Arrow({g.center.x - half * g.direction.x, g.center.y - half * g.direction.y},
                      {2.0 * half * g.direction.x, 2.0 * half * g.direction.y},
                      LineWidth(0.15 * style.gust_marker_length_m, style, camera), 0.0,
                      palette::kGust);
  }

  // cones keep their proportions when widened for a far camera
  const double radius =
      std::max(style.cone_radius_m, style.min_cone_radius_px * camera.metres_per_pixel);
  const double height = style.cone_height_m * radius / style.cone_radius_m;
  for (const Point2& c : track.cones) {
    out->solid.Cone({c.x, c.y, 0.0}, radius, height, palette::kCone);
  }
}

void BuildFrameMeshes(const FrameScene& frame, const SceneStyle& style, const Camera& camera,
                      SceneMeshes* out) {
  const double path = LineWidth(style.path_width_m, style, camera);
  out->ground.Polyline(frame.trail, path, 0.0, palette::kTrail);
  out->ground.Polyline(frame.nmpc_path, path, 0.0, palette::kNmpcPath);
  const double arrow = LineWidth(style.wind_arrow_width_m, style, camera);
  for (const WindArrow& w : frame.wind) {
    out->ground.Arrow(
        w.position,
        {w.velocity.x * style.wind_arrow_scale_s, w.velocity.y * style.wind_arrow_scale_s}, arrow,
        0.0, palette::kWind);
  }

  AddCar(frame, &out->solid);

  const double line = LineWidth(style.outline_width_m, style, camera);
  const CarDimensions& d = frame.car_dimensions;
  const std::pair<const std::optional<Pose2>*, Rgba> outlines[] = {
      {&frame.reference_pose, palette::kReferencePose},
      {&frame.predicted_pose, palette::kPredictedPose},
      {&frame.delayed_pose, palette::kDelayedPose},
      {&frame.compared_pose, palette::kComparedPose}};
  for (const auto& [pose, color] : outlines) {
    if (pose->has_value()) {
      out->overlay.PoseOutline(**pose, d.length_m, d.width_m, line, 0.0, color);
    }
  }
}

}  // namespace teleopsim::render
