#pragma once

#include <array>

namespace teleopsim::render {

// The little linear algebra a camera needs, in double precision; matrices are column-major like
// OpenGL's, so m[col * 4 + row].

struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
};

struct Vec4 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  double w = 0.0;
};

struct Mat4 {
  std::array<double, 16> m{};

  static Mat4 Identity();
  double operator()(int row, int col) const { return m[col * 4 + row]; }
  double& operator()(int row, int col) { return m[col * 4 + row]; }
  std::array<float, 16> ToFloat() const;
};

Mat4 operator*(const Mat4& a, const Mat4& b);
Vec4 operator*(const Mat4& a, const Vec4& v);

// Right-handed view matrix looking from `eye` at `target`.
Mat4 LookAt(const Vec3& eye, const Vec3& target, const Vec3& up);
// OpenGL perspective projection; fov_y in rad.
Mat4 Perspective(double fov_y, double aspect, double near_m, double far_m);
// OpenGL orthographic projection of the view-space box.
Mat4 Orthographic(double left, double right, double bottom, double top, double near_m,
                  double far_m);

}  // namespace teleopsim::render
