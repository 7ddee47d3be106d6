#pragma once

#include <array>
#include <cmath>
#include <cstddef>

// Exact second derivatives of the NMPC's shooting increments (control/nmpc_derivatives.cpp):
// one forward pass in a value type that carries a gradient and a Hessian.
namespace teleopsim::control::nmpc_ad {

// The increment depends on the interval's initial yaw only through a rotation (every RK4 stage's
// heading is that yaw plus a yaw-free offset), so its derivatives come from the increment in the
// frame of that yaw, a function of u = (v, delta, steer_rate, accel), and the rotation.
constexpr int kLocalArgs = 4;
constexpr int kLocalPairs = kLocalArgs * (kLocalArgs + 1) / 2;

// Lower triangle of a symmetric matrix, row by row: entry (i, j), j <= i.
constexpr std::size_t Pair(std::size_t i, std::size_t j) {
  return i * (i + 1) / 2 + j;
}

// Second-order forward mode in u: a value with its gradient and Hessian (lower triangle), exact
// to rounding, from one pass of the model.
struct Taylor2 {
  double value = 0.0;
  std::array<double, kLocalArgs> gradient{};
  std::array<double, kLocalPairs> hessian{};
};

inline Taylor2 Seed(double value, std::size_t i) {
  Taylor2 r;
  r.value = value;
  r.gradient[i] = 1.0;
  return r;
}

// a + sign b
inline Taylor2 Combine(const Taylor2& a, const Taylor2& b, double sign) {
  Taylor2 r;
  r.value = a.value + sign * b.value;
  for (std::size_t i = 0; i < kLocalArgs; ++i) {
    r.gradient[i] = a.gradient[i] + sign * b.gradient[i];
  }
  for (std::size_t e = 0; e < kLocalPairs; ++e) {
    r.hessian[e] = a.hessian[e] + sign * b.hessian[e];
  }
  return r;
}

inline Taylor2 operator+(const Taylor2& a, const Taylor2& b) {
  return Combine(a, b, 1.0);
}
inline Taylor2 operator-(const Taylor2& a, const Taylor2& b) {
  return Combine(a, b, -1.0);
}
inline Taylor2 operator+(Taylor2 a, double s) {
  a.value += s;
  return a;
}
inline Taylor2 operator+(double s, const Taylor2& a) {
  return a + s;
}
inline Taylor2 operator*(double s, Taylor2 a) {
  a.value *= s;
  for (double& g : a.gradient) {
    g *= s;
  }
  for (double& h : a.hessian) {
    h *= s;
  }
  return a;
}
inline Taylor2 operator*(const Taylor2& a, double s) {
  return s * a;
}
inline Taylor2 operator*(const Taylor2& a, const Taylor2& b) {
  Taylor2 r;
  r.value = a.value * b.value;
  for (std::size_t i = 0; i < kLocalArgs; ++i) {
    r.gradient[i] = a.value * b.gradient[i] + b.value * a.gradient[i];
    for (std::size_t j = 0; j <= i; ++j) {
      const std::size_t e = Pair(i, j);
      r.hessian[e] = a.value * b.hessian[e] + b.value * a.hessian[e] +
                     a.gradient[i] * b.gradient[j] + a.gradient[j] * b.gradient[i];
    }
  }
  return r;
}
// f(a) from f, f' and f'' at a's value.
inline Taylor2 Compose(const Taylor2& a, double f, double df, double d2f) {
  Taylor2 r;
  r.value = f;
  for (std::size_t i = 0; i < kLocalArgs; ++i) {
    r.gradient[i] = df * a.gradient[i];
    for (std::size_t j = 0; j <= i; ++j) {
      const std::size_t e = Pair(i, j);
      r.hessian[e] = df * a.hessian[e] + d2f * a.gradient[i] * a.gradient[j];
    }
  }
  return r;
}
inline Taylor2 operator/(double s, const Taylor2& a) {
  const double inv = 1.0 / a.value;
  return Compose(a, s * inv, -s * inv * inv, 2.0 * s * inv * inv * inv);
}
inline Taylor2 sqrt(const Taylor2& a) {
  const double r = std::sqrt(a.value);
  return Compose(a, r, 0.5 / r, -0.25 / (r * a.value));
}
inline Taylor2 sin(const Taylor2& a) {
  const double s = std::sin(a.value);
  return Compose(a, s, std::cos(a.value), -s);
}
inline Taylor2 cos(const Taylor2& a) {
  const double c = std::cos(a.value);
  return Compose(a, c, -std::sin(a.value), -c);
}
inline Taylor2 tan(const Taylor2& a) {
  const double t = std::tan(a.value);
  const double sec2 = 1.0 + t * t;
  return Compose(a, t, sec2, 2.0 * t * sec2);
}

}  // namespace teleopsim::control::nmpc_ad
