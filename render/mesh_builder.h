#pragma once

#include <cstdint>
#include <vector>

#include "render/palette.h"
#include "render/scene.h"
#include "render/transform.h"

namespace teleopsim::render {

// One vertex of the scene shader: position in W (float is enough within a few km of the
// origin) and a colour with baked shading.
struct Vertex {
  float x = 0.0F;
  float y = 0.0F;
  float z = 0.0F;
  Rgba color;
};
static_assert(sizeof(Vertex) == 16);

// Accumulates unindexed triangles (GL_TRIANGLES). Lines are drawn as ground ribbons of a given
// width in metres because GL 3.3 core has no portable wide lines.
class MeshBuilder {
 public:
  void Clear() { vertices_.clear(); }
  const std::vector<Vertex>& vertices() const { return vertices_; }

  void Triangle(const Vec3& a, const Vec3& b, const Vec3& c, Rgba color);
  void Quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Rgba color);
  // Solid polyline `width_m` wide at height z with mitred joins.
  void Polyline(const std::vector<Point2>& points, double width_m, double z, Rgba color);
  // Dashes of `dash_m` separated by `gap_m` along the polyline, starting with a dash.
  void DashedPolyline(const std::vector<Point2>& points, double width_m, double dash_m,
                      double gap_m, double z, Rgba color);
  // Band between two polylines of equal length, coloured per sample pair.
  void Ribbon(const std::vector<Point2>& left, const std::vector<Point2>& right,
              const std::vector<Rgba>& colors, double z);
  // Box on its bottom-centre point, rotated by yaw about z; faces shaded by a fixed sun.
  void Box(const Vec3& bottom_center, double yaw, double length_m, double width_m, double height_m,
           Rgba color);
  void Cone(const Vec3& base_center, double radius_m, double height_m, Rgba color);
  // Flat arrow from `tail` along `vec` (its length in metres) with a head.
  void Arrow(const Point2& tail, const Point2& vec, double width_m, double z, Rgba color);
  // Footprint outline of a car at `pose` plus a tick from the centre to the front edge.
  void PoseOutline(const Pose2& pose, double length_m, double width_m, double line_m, double z,
                   Rgba color);

 private:
  void Segment(const Point2& a, const Point2& b, double width_m, double z, Rgba color);

  std::vector<Vertex> vertices_;
};

// Shading factor of a face with this unit normal under the fixed sun, in [0.45, 1].
double SunShade(const Vec3& normal);
// Colour scaled by a shading factor in [0, 1], alpha kept.
Rgba Shade(Rgba color, double factor);
// Linear blend from a (t = 0) to b (t = 1).
Rgba Mix(Rgba a, Rgba b, double t);

}  // namespace teleopsim::render
