#pragma once

#include <optional>
#include <string>
#include <vector>

namespace teleopsim::render {

// The renderer's view of the world: plain values that app/ fills from the simulation state or
// from a run's timeseries.csv. World frame W: x east, y north, z up, metres; yaw is measured
// counter-clockwise from +x in radians. Nothing here refers to physics or control types.

// A point on the ground plane, m.
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

// A planar pose of the car's reference point (the middle of the wheelbase).
struct Pose2 {
  double x = 0.0;    // m
  double y = 0.0;    // m
  double yaw = 0.0;  // rad
};

struct RegionLabel {
  std::string name;  // e.g. "A"
  Point2 anchor;     // where the letter is drawn, m
};

struct GustMarker {
  Point2 center;     // centre of the gust along the road, m
  Point2 direction;  // unit vector the wind blows toward
};

// Static for a whole run: built once per track.
struct TrackScene {
  std::vector<Point2> centerline;  // centreline samples in driving order, m
  std::vector<Point2> left_edge;   // paved edges, one point per centreline sample, m
  std::vector<Point2> right_edge;
  std::vector<double> mu;  // peak friction per centreline sample (road tint), -
  std::vector<RegionLabel> regions;
  std::vector<Point2> cones;  // cone positions, m
  std::vector<GustMarker> gusts;
};

struct CarDimensions {
  double length_m = 4.7;     // body length, m
  double width_m = 1.8;      // body width, m
  double wheelbase_m = 2.7;  // m
  double track_m = 1.55;     // distance between the left and right wheel centres, m
};

// A wind vector drawn as an arrow whose length scales with the speed.
struct WindArrow {
  Point2 position;  // tail of the arrow, m
  Point2 velocity;  // wind velocity, m/s
};

// Values shown by the HUD; the sim time shown is FrameScene::t.
struct HudValues {
  std::string mode;                             // mode id, e.g. "delay-srpt"
  double v_ref_mps = 0.0;                       // commanded speed, m/s
  double speed_mps = 0.0;                       // actual speed, m/s
  double steering_wheel_rad = 0.0;              // steering-wheel angle, rad, left positive
  double tau1_s = 0.0;                          // uplink delay, s
  double tau2_s = 0.0;                          // downlink delay (age of the newest frame), s
  double cross_track_error_m = 0.0;             // left positive, m
  std::string region;                           // region the car is in
  std::optional<double> lateral_capacity_mps2;  // SRPT: the car's grip estimate (inf: off)
  std::vector<float> cte_history_m;             // recent cross-track errors, oldest first, m
  double cte_history_span_s = 0.0;              // time covered by cte_history_m, s
};

// Everything that changes from frame to frame.
struct FrameScene {
  double t = 0.0;                     // simulated time, s
  Pose2 car;                          // actual pose
  double road_wheel_angle_rad = 0.0;  // front road-wheel angle, left positive, rad
  CarDimensions car_dimensions;
  std::optional<Pose2> delayed_pose;    // what the operator sees (newest downlink frame)
  std::optional<Pose2> predicted_pose;  // Smith-predicted pose
  std::optional<Pose2> reference_pose;  // SRPT reference pose
  std::optional<Pose2> compared_pose;   // another run's car at the same simulated time (GUI)
  std::vector<Point2> nmpc_path;        // NMPC predicted path, m
  std::vector<Point2> trail;            // path driven so far (or its recent part), m
  std::vector<WindArrow> wind;
  HudValues hud;
};

}  // namespace teleopsim::render
