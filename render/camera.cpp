#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace teleopsim::render {
namespace {

// near/far planes: tight enough for a 24-bit depth buffer at road-marking offsets
constexpr double kChaseNear = 0.5;       // m
constexpr double kChaseFar = 1500;       // m
constexpr double kTopEyeHeight = 300.0;  // m, far above anything drawn

void Extend(Bounds2* b, const Point2& p, bool* first) {
  if (*first) {
    *b = {p.x, p.y, p.x, p.y};
    *first = false;
    return;
  }
  b->min_x = std::min(b->min_x, p.x);
  b->min_y = std::min(b->min_y, p.y);
  b->max_x = std::max(b->max_x, p.x);
  b->max_y = std::max(b->max_y, p.y);
}

// A north-up orthographic camera over (cx, cy) showing half_h metres above and below.
Camera TopDown(CameraMode mode, double cx, double cy, double half_h, int width, int height) {
  const double aspect = static_cast<double>(width) / height;
  const double half_w = half_h * aspect;
  Camera c;
  c.mode = mode;
  c.width = width;
  c.height = height;
  c.eye = {cx, cy, kTopEyeHeight};
  const Mat4 view = LookAt(c.eye, {cx, cy, 0.0}, {0.0, 1.0, 0.0});
  c.view_proj = Orthographic(-half_w, half_w, -half_h, half_h, 1.0, 2.0 * kTopEyeHeight) * view;
  c.metres_per_pixel = 2.0 * half_h / height;
  return c;
}

}  // namespace

std::string_view CameraModeName(CameraMode mode) {
  switch (mode) {
    case CameraMode::kChase:
      return "chase";
    case CameraMode::kTop:
      return "top";
    case CameraMode::kOverview:
      return "overview";
  }
  return "chase";
}

std::optional<CameraMode> ParseCameraMode(std::string_view name) {
  for (CameraMode mode : {CameraMode::kChase, CameraMode::kTop, CameraMode::kOverview}) {
    if (CameraModeName(mode) == name) {
      return mode;
    }
  }
  return std::nullopt;
}

Bounds2 SceneBounds(const TrackScene& track) {
  Bounds2 b{-0.5, -0.5, 0.5, 0.5};
  bool first = true;
  for (const auto* points :
       {&track.centerline, &track.left_edge, &track.right_edge, &track.cones}) {
    for (const Point2& p : *points) {
      Extend(&b, p, &first);
    }
  }
  for (const RegionLabel& r : track.regions) {
    Extend(&b, r.anchor, &first);
  }
  return b;
}

std::optional<PixelPoint> Camera::Project(const Vec3& p_W) const {
  const Vec4 clip = view_proj * Vec4{p_W.x, p_W.y, p_W.z, 1.0};
  if (clip.w <= 1e-9) {
    return std::nullopt;
  }
  const double ndc_x = clip.x / clip.w;
  const double ndc_y = clip.y / clip.w;
  return PixelPoint{(ndc_x + 1.0) / 2.0 * width, (1.0 - ndc_y) / 2.0 * height};
}

Camera MakeCamera(CameraMode mode, const CameraConfig& config, const Bounds2& track_bounds,
                  const Pose2& car, int width, int height) {
  switch (mode) {
    case CameraMode::kTop:
      return TopDown(mode, car.x, car.y, config.top_view_height_m / 2.0, width, height);
    case CameraMode::kOverview: {
      const double w =
          (track_bounds.max_x - track_bounds.min_x) * (1.0 + 2.0 * config.overview_margin);
      const double h =
          (track_bounds.max_y - track_bounds.min_y) * (1.0 + 2.0 * config.overview_margin);
      const double aspect = static_cast<double>(width) / height;
      const double half_h = std::max(h, w / aspect) / 2.0;
      return TopDown(mode, (track_bounds.min_x + track_bounds.max_x) / 2.0,
                     (track_bounds.min_y + track_bounds.max_y) / 2.0, half_h, width, height);
    }
    case CameraMode::kChase:
      break;
  }
  const double cy = std::cos(car.yaw);
  const double sy = std::sin(car.yaw);
  Camera c;
  c.mode = CameraMode::kChase;
  c.width = width;
  c.height = height;
  c.eye = {car.x - config.chase_distance_m * cy, car.y - config.chase_distance_m * sy,
           config.chase_height_m};
  const Vec3 target{car.x + config.chase_look_ahead_m * cy, car.y + config.chase_look_ahead_m * sy,
                    0.0};
  const double fov = config.fov_y_deg * std::numbers::pi / 180.0;
  c.view_proj = Perspective(fov, static_cast<double>(width) / height, kChaseNear, kChaseFar) *
                LookAt(c.eye, target, {0.0, 0.0, 1.0});
  return c;
}

}  // namespace teleopsim::render
