#include "render/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace teleopsim::render {
namespace {

constexpr double kMiterLimit = 2.0;  // longest mitre, in half widths, before a join is clipped
constexpr double kSamePoint_m = 1e-9;
// unit vector toward the sun: from the south-west, high, so no two box faces shade the same
constexpr Vec3 kSun{-0.36, -0.48, 0.80};

struct P2 {
  double x = 0.0;
  double y = 0.0;
};
P2 operator+(P2 a, P2 b) {
  return {a.x + b.x, a.y + b.y};
}
P2 operator-(P2 a, P2 b) {
  return {a.x - b.x, a.y - b.y};
}
P2 operator*(P2 a, double k) {
  return {a.x * k, a.y * k};
}
double Dot(P2 a, P2 b) {
  return a.x * b.x + a.y * b.y;
}
double Norm(P2 a) {
  return std::sqrt(Dot(a, a));
}
P2 Perp(P2 a) {
  return {-a.y, a.x};
}  // left normal
P2 Unit(P2 a) {
  return a * (1.0 / Norm(a));
}
P2 ToP2(const Point2& p) {
  return {p.x, p.y};
}

Vertex MakeVertex(P2 p, double z, Rgba color) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(z), color};
}
Vertex MakeVertex(const Vec3& p, Rgba color) {
  return {static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), color};
}

std::vector<P2> WithoutDuplicates(const std::vector<Point2>& points) {
  std::vector<P2> out;
  out.reserve(points.size());
  for (const Point2& p : points) {
    if (out.empty() || Norm(ToP2(p) - out.back()) > kSamePoint_m) {
      out.push_back(ToP2(p));
    }
  }
  return out;
}

}  // namespace

double SunShade(const Vec3& n) {
  const double d = n.x * kSun.x + n.y * kSun.y + n.z * kSun.z;
  return 0.45 + 0.55 * std::max(0.0, d);
}

Rgba Shade(Rgba color, double factor) {
  const auto scale = [factor](std::uint8_t c) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(c * factor), 0L, 255L));
  };
  return {scale(color.r), scale(color.g), scale(color.b), color.a};
}

Rgba Mix(Rgba a, Rgba b, double t) {
  const auto mix = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(x + (y - x) * t), 0L, 255L));
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b), mix(a.a, b.a)};
}

void MeshBuilder::Triangle(const Vec3& a, const Vec3& b, const Vec3& c, Rgba color) {
  vertices_.push_back(MakeVertex(a, color));
  vertices_.push_back(MakeVertex(b, color));
  vertices_.push_back(MakeVertex(c, color));
}

void MeshBuilder::Quad(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Rgba color) {
  Triangle(a, b, c, color);
  Triangle(a, c, d, color);
}

void MeshBuilder::Segment(const Point2& a, const Point2& b, double width_m, double z, Rgba color) {
  const P2 pa = ToP2(a);
  const P2 pb = ToP2(b);
  if (Norm(pb - pa) <= kSamePoint_m) {
    return;
  }
  const P2 n = Perp(Unit(pb - pa)) * (width_m / 2.0);
  const P2 q[4] = {pa + n, pb + n, pb - n, pa - n};
  Quad({q[0].x, q[0].y, z}, {q[1].x, q[1].y, z}, {q[2].x, q[2].y, z}, {q[3].x, q[3].y, z}, color);
}

void MeshBuilder::Polyline(const std::vector<Point2>& points, double width_m, double z,
                           Rgba color) {
  const std::vector<P2> p = WithoutDuplicates(points);
  const std::size_t n = p.size();
  if (n < 2) {
    return;
  }
  // a loop whose ends meet is joined at its ends too
  const bool closed = n > 2 && Norm(p[0] - p[n - 1]) <= kSamePoint_m;
  const double half = width_m / 2.0;
  std::vector<P2> left(n);
  std::vector<P2> right(n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool has_prev = i > 0 || closed;
    const bool has_next = i + 1 < n || closed;
    const P2 d_prev = has_prev ? Unit(p[i] - p[i > 0 ? i - 1 : n - 2]) : P2{};
    const P2 d_next = has_next ? Unit(p[i + 1 < n ? i + 1 : 1] - p[i]) : P2{};
    P2 normal = Perp(has_prev ? d_prev : d_next);
    double scale = 1.0;
    const P2 sum = d_prev + d_next;
    if (has_prev && has_next && Norm(sum) > 1e-6) {
      normal = Perp(Unit(sum));
      scale = std::min(kMiterLimit, 1.0 / std::max(Dot(normal, Perp(d_prev)), 1e-6));
    }
    left[i] = p[i] + normal * (half * scale);
    right[i] = p[i] - normal * (half * scale);
  }
  for (std::size_t i = 0; i + 1 < n; ++i) {
    Quad({left[i].x, left[i].y, z}, {left[i + 1].x, left[i + 1].y, z},
         {right[i + 1].x, right[i + 1].y, z}, {right[i].x, right[i].y, z}, color);
  }
}

void MeshBuilder::DashedPolyline(const std::vector<Point2>& points, double width_m, double dash_m,
                                 double gap_m, double z, Rgba color) {
  const std::vector<P2> p = WithoutDuplicates(points);
  if (p.size() < 2 || dash_m <= 0.0) {
    return;
  }
  std::vector<double> cum(p.size(), 0.0);  // arc length at each point
  for (std::size_t i = 1; i < p.size(); ++i) {
    cum[i] = cum[i - 1] + Norm(p[i] - p[i - 1]);
  }
  const double period = dash_m + std::max(gap_m, 0.0);
  std::size_t j = 0;  // segment holding the current arc length; dashes only move forward
  const auto at = [&](double s) {
    while (j + 2 < p.size() && cum[j + 1] < s) {
      ++j;
    }
    const double u = (s - cum[j]) / (cum[j + 1] - cum[j]);
    const P2 q = p[j] + (p[j + 1] - p[j]) * u;
    return Point2{q.x, q.y};
  };
  std::vector<Point2> dash;
  for (int k = 0; k * period < cum.back(); ++k) {
    const double start = k * period;
    const double end = std::min(start + dash_m, cum.back());
    dash.assign(1, at(start));
    // the polyline's own corners inside the dash keep it on the curve
    for (std::size_t i = j + 1; i < p.size() && cum[i] < end; ++i) {
      dash.push_back({p[i].x, p[i].y});
    }
    dash.push_back(at(end));
    Polyline(dash, width_m, z, color);
  }
}

void MeshBuilder::Ribbon(const std::vector<Point2>& left, const std::vector<Point2>& right,
                         const std::vector<Rgba>& colors, double z) {
  const std::size_t n = std::min({left.size(), right.size(), colors.size()});
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const Vertex l0 = MakeVertex(ToP2(left[i]), z, colors[i]);
    const Vertex l1 = MakeVertex(ToP2(left[i + 1]), z, colors[i + 1]);
    const Vertex r0 = MakeVertex(ToP2(right[i]), z, colors[i]);
    const Vertex r1 = MakeVertex(ToP2(right[i + 1]), z, colors[i + 1]);
    vertices_.insert(vertices_.end(), {l0, l1, r1, l0, r1, r0});
  }
}

void MeshBuilder::Box(const Vec3& bottom_center, double yaw, double length_m, double width_m,
                      double height_m, Rgba color) {
  const P2 f{std::cos(yaw), std::sin(yaw)};
  const P2 l = Perp(f);
  const P2 c{bottom_center.x, bottom_center.y};
  const double z0 = bottom_center.z;
  const double z1 = z0 + height_m;
  const P2 hf = f * (length_m / 2.0);
  const P2 hl = l * (width_m / 2.0);
  const P2 fl = c + hf + hl;
  const P2 fr = c + hf - hl;
  const P2 rr = c - hf - hl;
  const P2 rl = c - hf + hl;
  const auto v = [](P2 p, double z) { return Vec3{p.x, p.y, z}; };
  Quad(v(fl, z1), v(rl, z1), v(rr, z1), v(fr, z1), Shade(color, SunShade({0.0, 0.0, 1.0})));
  Quad(v(fr, z0), v(fr, z1), v(fl, z1), v(fl, z0), Shade(color, SunShade({f.x, f.y, 0.0})));
  Quad(v(rl, z0), v(rl, z1), v(rr, z1), v(rr, z0), Shade(color, SunShade({-f.x, -f.y, 0.0})));
  Quad(v(fl, z0), v(fl, z1), v(rl, z1), v(rl, z0), Shade(color, SunShade({l.x, l.y, 0.0})));
  Quad(v(rr, z0), v(rr, z1), v(fr, z1), v(fr, z0), Shade(color, SunShade({-l.x, -l.y, 0.0})));
}

void MeshBuilder::Cone(const Vec3& base_center, double radius_m, double height_m, Rgba color) {
  constexpr int kSides = 12;
  const Vec3 apex{base_center.x, base_center.y, base_center.z + height_m};
  const double slant = std::hypot(radius_m, height_m);
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kSides;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
    const double am = (a0 + a1) / 2.0;
    const Vec3 n{std::cos(am) * height_m / slant, std::sin(am) * height_m / slant,
                 radius_m / slant};
    Triangle({base_center.x + radius_m * std::cos(a0), base_center.y + radius_m * std::sin(a0),
              base_center.z},
             {base_center.x + radius_m * std::cos(a1), base_center.y + radius_m * std::sin(a1),
              base_center.z},
             apex, Shade(color, SunShade(n)));
  }
}

void MeshBuilder::Arrow(const Point2& tail, const Point2& vec, double width_m, double z,
                        Rgba color) {
  const P2 v = ToP2(vec);
  const double len = Norm(v);
  if (len <= kSamePoint_m) {
    return;
  }
  const P2 d = v * (1.0 / len);
  const double head = std::min(0.4 * len, 4.0 * width_m);
  const P2 t = ToP2(tail);
  const P2 neck = t + d * (len - head);
  const P2 tip = t + v;
  Segment(tail, {neck.x, neck.y}, width_m, z, color);
  const P2 side = Perp(d) * (1.5 * width_m);
  Triangle({tip.x, tip.y, z}, {neck.x + side.x, neck.y + side.y, z},
           {neck.x - side.x, neck.y - side.y, z}, color);
}

void MeshBuilder::PoseOutline(const Pose2& pose, double length_m, double width_m, double line_m,
                              double z, Rgba color) {
  const P2 f{std::cos(pose.yaw), std::sin(pose.yaw)};
  const P2 c{pose.x, pose.y};
  const P2 hf = f * (length_m / 2.0);
  const P2 hl = Perp(f) * (width_m / 2.0);
  const auto pt = [](P2 p) { return Point2{p.x, p.y}; };
  Polyline({pt(c + hf + hl), pt(c - hf + hl), pt(c - hf - hl), pt(c + hf - hl), pt(c + hf + hl)},
           line_m, z, color);
  Segment(pt(c), pt(c + hf), line_m, z, color);
}

}  // namespace teleopsim::render
