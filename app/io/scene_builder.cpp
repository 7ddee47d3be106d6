#include "app/io/scene_builder.h"

#include <cmath>
#include <optional>

namespace teleopsim::app {
namespace {

constexpr double kRegionLabelOffset_m = 4.0;  // letters this far beyond the left edge
// a step of the car longer than this beyond twice its speed's worth is a reset, not driving
constexpr double kJumpSlack_m = 1.0;
constexpr double kMinWindArrow_mps = 0.5;  // calmer air draws no arrow
constexpr double kWindArrowGap_m = 0.3;    // between the car's side and the arrow's tail

render::Point2 ToPoint(const Eigen::Vector2d& p) {
  return {p.x(), p.y()};
}

// the point `lateral_m` to the left of the centreline at s
render::Point2 Beside(const physics::Track& track, double s, double lateral_m) {
  const physics::CenterlinePoint c = track.At(s);
  const Eigen::Vector2d left(-c.tangent_W.y(), c.tangent_W.x());
  return ToPoint(c.p_W + lateral_m * left);
}

std::optional<render::Pose2> MidWheelbaseIf(const std::optional<control::Pose2>& cg,
                                            const physics::VehicleParams& vehicle) {
  if (!cg)
    return std::nullopt;
  return MidWheelbase(*cg, vehicle);
}

void UpdateTrail(const FrameSample& sample, TrailState* state) {
  const render::Point2 p{sample.X_WV.x, sample.X_WV.y};
  if (state->last_t >= 0.0) {
    const double step = std::hypot(p.x - state->last_p.x, p.y - state->last_p.y);
    const double drivable = 2.0 * std::abs(sample.speed) * (sample.t - state->last_t);
    if (step > drivable + kJumpSlack_m)
      state->trail.clear();  // a line across the reset would be a path nobody drove
  }
  const bool spaced = state->trail.empty() ||
                      std::hypot(p.x - state->trail.back().x, p.y - state->trail.back().y) >=
                          TrailState::kTrailSpacing_m;
  if (spaced)
    state->trail.push_back(p);
  state->last_t = sample.t;
  state->last_p = p;

  state->cte.push_back({sample.t, sample.cte});
  while (state->cte.front().t < sample.t - TrailState::kCteHistory_s) {
    state->cte.pop_front();
  }
}

render::CarDimensions Dimensions(const physics::VehicleParams& vehicle) {
  render::CarDimensions d;  // the body's length and width: the renderer's mid-size sedan
  d.wheelbase_m = vehicle.wheelbase();
  d.track_m = vehicle.front.track_m;
  return d;
}

}  // namespace

// ahead of the CG by (lF - lR) / 2
render::Pose2 MidWheelbase(const control::Pose2& cg, const physics::VehicleParams& vehicle) {
  const double ahead = (vehicle.cg_to_front_m - vehicle.cg_to_rear_m) / 2.0;
  return {cg.x + ahead * std::cos(cg.yaw), cg.y + ahead * std::sin(cg.yaw), cg.yaw};
}

render::TrackScene BuildTrackScene(const physics::Track& track) {
  const double half = track.def().width_m / 2.0;
  render::TrackScene scene;
  for (const physics::CenterlinePoint& c : track.samples()) {
    scene.centerline.push_back(ToPoint(c.p_W));
    scene.left_edge.push_back(Beside(track, c.s, half));
    scene.right_edge.push_back(Beside(track, c.s, -half));
    scene.mu.push_back(track.MuAt(c.s));
  }
  for (const physics::TrackRegion& r : track.regions()) {
    scene.regions.push_back(
        {r.name, Beside(track, (r.s_start + r.s_end) / 2.0, half + kRegionLabelOffset_m)});
  }
  for (const physics::TrackCone& c : track.cones()) {
    scene.cones.push_back(ToPoint(c.p_W));
  }
  for (const physics::TrackGust& g : track.gusts()) {
    scene.gusts.push_back({ToPoint(track.At(g.center_s).p_W), ToPoint(g.direction_W)});
  }
  return scene;
}

render::FrameScene BuildFrameScene(const FrameSample& sample, const physics::VehicleParams& vehicle,
                                   const std::string& mode_name, const physics::Track& track,
                                   TrailState* trail) {
  UpdateTrail(sample, trail);
  render::FrameScene f;
  f.t = sample.t;
  f.car = MidWheelbase(sample.X_WV, vehicle);
  f.road_wheel_angle_rad = sample.road_wheel;
  f.car_dimensions = Dimensions(vehicle);
  f.delayed_pose = MidWheelbaseIf(sample.delayed, vehicle);
  f.predicted_pose = MidWheelbaseIf(sample.predicted, vehicle);
  f.reference_pose = MidWheelbaseIf(sample.reference, vehicle);
  for (const control::Pose2& p : sample.nmpc_path) {
    f.nmpc_path.push_back({p.x, p.y});
  }
  f.trail = trail->trail;
  f.trail.push_back({sample.X_WV.x, sample.X_WV.y});  // up to the car, between spaced points

  // the wind across the road, drawn downwind of the car where it pushes it
  const physics::TrackProjection proj =
      track.ProjectNear({sample.X_WV.x, sample.X_WV.y}, sample.X_WV.yaw, trail->s_hint);
  trail->s_hint = proj.s;
  if (std::abs(sample.wind_across) >= kMinWindArrow_mps) {
    const Eigen::Vector2d tangent = track.At(proj.s).tangent_W;
    const Eigen::Vector2d left(-tangent.y(), tangent.x());
    const Eigen::Vector2d downwind = std::copysign(1.0, sample.wind_across) * left;
    const Eigen::Vector2d tail = Eigen::Vector2d(f.car.x, f.car.y) +
                                 (f.car_dimensions.width_m / 2.0 + kWindArrowGap_m) * downwind;
    f.wind.push_back({ToPoint(tail), ToPoint(sample.wind_across * left)});
  }

  render::HudValues& h = f.hud;
  h.mode = mode_name;
  h.v_ref_mps = sample.v_ref;
  h.speed_mps = sample.speed;
  h.steering_wheel_rad = sample.steer_wheel;
  h.tau1_s = sample.tau1;
  h.tau2_s = sample.tau2;
  h.cross_track_error_m = sample.cte;
  h.region = sample.region;
  h.lateral_capacity_mps2 = sample.lateral_capacity;
  for (const TrailState::CteSample& c : trail->cte) {
    h.cte_history_m.push_back(static_cast<float>(c.cte));
  }
  h.cte_history_span_s = trail->cte.back().t - trail->cte.front().t;
  return f;
}

}  // namespace teleopsim::app
