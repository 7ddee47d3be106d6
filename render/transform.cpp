#include "render/transform.h"

#include <cmath>

namespace teleopsim::render {
namespace {

Vec3 Sub(const Vec3& a, const Vec3& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
double Dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 Cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 Normalized(const Vec3& a) {
  const double n = std::sqrt(Dot(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

}  // namespace

Mat4 Mat4::Identity() {
  Mat4 r;
  for (int i = 0; i < 4; ++i) {
    r(i, i) = 1.0;
  }
  return r;
}

std::array<float, 16> Mat4::ToFloat() const {
  std::array<float, 16> f{};
  for (int i = 0; i < 16; ++i) {
    f[i] = static_cast<float>(m[i]);
  }
  return f;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) {
        sum += a(row, k) * b(k, col);
      }
      r(row, col) = sum;
    }
  }
  return r;
}

Vec4 operator*(const Mat4& a, const Vec4& v) {
  const double in[4] = {v.x, v.y, v.z, v.w};
  double out[4] = {0.0, 0.0, 0.0, 0.0};
  for (int row = 0; row < 4; ++row) {
    for (int k = 0; k < 4; ++k) {
      out[row] += a(row, k) * in[k];
    }
  }
  return {out[0], out[1], out[2], out[3]};
}

Mat4 LookAt(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = Normalized(Sub(target, eye));
  const Vec3 s = Normalized(Cross(f, up));
  const Vec3 u = Cross(s, f);
  Mat4 r = Mat4::Identity();
  r(0, 0) = s.x;
  r(0, 1) = s.y;
  r(0, 2) = s.z;
  r(1, 0) = u.x;
  r(1, 1) = u.y;
  r(1, 2) = u.z;
  r(2, 0) = -f.x;
  r(2, 1) = -f.y;
  r(2, 2) = -f.z;
  r(0, 3) = -Dot(s, eye);
  r(1, 3) = -Dot(u, eye);
  r(2, 3) = Dot(f, eye);
  return r;
}

Mat4 Perspective(double fov_y, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(fov_y / 2.0);
  Mat4 r;
  r(0, 0) = f / aspect;
  r(1, 1) = f;
  r(2, 2) = (far_m + near_m) / (near_m - far_m);
  r(2, 3) = 2.0 * far_m * near_m / (near_m - far_m);
  r(3, 2) = -1.0;
  return r;
}

Mat4 Orthographic(double left, double right, double bottom, double top, double near_m,
                  double far_m) {
  Mat4 r = Mat4::Identity();
  r(0, 0) = 2.0 / (right - left);
  r(1, 1) = 2.0 / (top - bottom);
  r(2, 2) = -2.0 / (far_m - near_m);
  r(0, 3) = -(right + left) / (right - left);
  r(1, 3) = -(top + bottom) / (top - bottom);
  r(2, 3) = -(far_m + near_m) / (far_m - near_m);
  return r;
}

}  // namespace teleopsim::render
