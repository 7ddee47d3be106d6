#pragma once

#include <optional>
#include <string_view>

#include "render/scene.h"
#include "render/transform.h"

namespace teleopsim::render {

enum class CameraMode {
  kChase,     // behind and above the car, looking ahead along its heading
  kTop,       // top-down, north up, centred on the car
  kOverview,  // top-down, north up, the whole track fitted
};

std::string_view CameraModeName(CameraMode mode);  // "chase", "top", "overview"
std::optional<CameraMode> ParseCameraMode(std::string_view name);

struct CameraConfig {
  double fov_y_deg = 50.0;           // chase camera vertical field of view, deg
  double chase_distance_m = 10.0;    // eye behind the car, m
  double chase_height_m = 4.5;       // eye above the ground, m
  double chase_look_ahead_m = 10.0;  // aim point ahead of the car, m
  double top_view_height_m = 40.0;   // ground extent the top camera shows vertically, m
  double overview_margin = 0.06;     // border around the fitted track, fraction of its extent
};

// Axis-aligned box on the ground, m.
struct Bounds2 {
  double min_x = 0.0;
  double min_y = 0.0;
  double max_x = 0.0;
  double max_y = 0.0;
};

// Box around the centreline, edges, cones and region labels (a unit box at the origin for an
// empty track).
Bounds2 SceneBounds(const TrackScene& track);

// Continuous pixel coordinates: origin at the top-left corner of the image, y down; the centre
// of pixel (i, j) is (i + 0.5, j + 0.5).
struct PixelPoint {
  double x = 0.0;
  double y = 0.0;
};

// A camera fixed for one frame: it depends only on the mode, the configuration, the track
// bounds, the car pose and the framebuffer size, so a frame is reproducible.
struct Camera {
  CameraMode mode = CameraMode::kChase;
  int width = 0;   // px
  int height = 0;  // px
  Mat4 view_proj = Mat4::Identity();
  Vec3 eye;                       // m
  double metres_per_pixel = 0.0;  // ground size of one pixel (top-down cameras), 0 for chase

  // nullopt for a point behind the eye
  std::optional<PixelPoint> Project(const Vec3& p_W) const;
};

Camera MakeCamera(CameraMode mode, const CameraConfig& config, const Bounds2& track_bounds,
                  const Pose2& car, int width, int height);

}  // namespace teleopsim::render
