#include "tests/render/test_scene.h"

#include <cmath>
#include <numbers>

namespace teleopsim::render::test {
namespace {

constexpr double kPi = std::numbers::pi;

struct Sample {
  Point2 p;
  double heading = 0.0;
  double mu = 1.0;
};

// Centreline of the loop, starting at the origin heading +x, counter-clockwise.
std::vector<Sample> Centerline() {
  std::vector<Sample> out;
  const double arc = kPi * kRadius_m;
  const double total = 2.0 * kStraight_m + 2.0 * arc;
  const int n = static_cast<int>(std::lround(total / kSpacing_m));
  for (int i = 0; i <= n; ++i) {
    double s = total * i / n;
    Sample q;
    if (s <= kStraight_m) {
      q = {{s, 0.0}, 0.0, 1.0};
    } else if ((s -= kStraight_m) <= arc) {
      const double a = s / kRadius_m;
      q = {{kStraight_m + kRadius_m * std::sin(a), kRadius_m - kRadius_m * std::cos(a)}, a, 0.5};
    } else if ((s -= arc) <= kStraight_m) {
      q = {{kStraight_m - s, 2.0 * kRadius_m}, kPi, 1.0};
    } else {
      const double a = (s - kStraight_m) / kRadius_m;
      q = {{-kRadius_m * std::sin(a), kRadius_m + kRadius_m * std::cos(a)}, kPi + a, 0.33};
    }
    out.push_back(q);
  }
  out.back().p = out.front().p;  // closed exactly
  return out;
}

}  // namespace

TrackScene StadiumTrack() {
  TrackScene t;
  for (const Sample& q : Centerline()) {
    const Point2 left{-std::sin(q.heading), std::cos(q.heading)};
    const double h = kWidth_m / 2.0;
    t.centerline.push_back(q.p);
    t.left_edge.push_back({q.p.x + h * left.x, q.p.y + h * left.y});
    t.right_edge.push_back({q.p.x - h * left.x, q.p.y - h * left.y});
    t.mu.push_back(q.mu);
  }
  // letters in the infield, next to their regions
  t.regions = {{"A", {12.0, 4.5}},
               {"B", {kStraight_m + kRadius_m - 4.5, kRadius_m}},
               {"C", {12.0, 2.0 * kRadius_m - 4.5}},
               {"D", {-kRadius_m + 4.5, kRadius_m}}};
  for (int i = 0; i < 4; ++i) {
    t.cones.push_back({4.0 + 5.0 * i, 2.0 * kRadius_m + (i % 2 == 0 ? 1.0 : -1.0)});
  }
  t.gusts.push_back({{12.0, 2.0 * kRadius_m}, {0.0, -1.0}});
  return t;
}

FrameScene StadiumFrame() {
  FrameScene f;
  f.t = 12.345;
  f.car = {10.03, 0.31, 0.05};  // off the pixel grid: no rasteriser tie-breaks on edges
  f.road_wheel_angle_rad = 0.15;
  f.delayed_pose = Pose2{7.0, 0.0, 0.0};
  f.predicted_pose = Pose2{10.6, 0.45, 0.06};
  f.reference_pose = Pose2{14.0, 0.2, 0.02};
  for (int i = 0; i <= 16; ++i) {
    const double x = 10.0 + 0.5 * i;
    f.nmpc_path.push_back({x, 0.3 - 0.1 * std::sin(0.4 * i)});
  }
  for (int i = 0; i <= 40; ++i) {
    const double x = 0.25 * i;
    f.trail.push_back({x, 0.3 * std::sin(0.3 * x)});
  }
  f.wind.push_back({{10.0, 3.0}, {0.0, -12.0}});
  HudValues& h = f.hud;
  h.mode = "delay-srpt";
  h.v_ref_mps = 26.0 / 3.6;
  h.speed_mps = 7.05;
  h.steering_wheel_rad = 16.0 * f.road_wheel_angle_rad;
  h.tau1_s = 0.060;
  h.tau2_s = 0.095;
  h.cross_track_error_m = 0.3;
  h.region.push_back('A');  // not = "A": GCC 12 -O3 reports a false -Wrestrict
  for (int i = 0; i < 100; ++i) {
    h.cte_history_m.push_back(static_cast<float>(0.8 * std::sin(0.12 * i)));
  }
  h.cte_history_span_s = 10.0;
  return f;
}

}  // namespace teleopsim::render::test
