#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "physics/track_def.h"
#include "physics/track_grid.h"

namespace teleopsim::physics {

// The centreline at one arc length, in the world frame W.
struct CenterlinePoint {
  double s = 0.0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();         // position, m
  double heading = 0.0;                                  // rad, unwrapped along the track
  Eigen::Vector2d tangent_W = Eigen::Vector2d::UnitX();  // unit tangent (cos, sin of heading)
  double curvature = 0.0;                                // 1/m, left positive
  double sharpness = 0.0;                                // d(curvature)/ds, 1/m^2
};

// A world point expressed in track coordinates.
struct TrackProjection {
  double s = 0.0;              // arc length of the closest centreline point, m
  double lateral_m = 0.0;      // offset of the point from the centreline, left positive, m
  double heading_error = 0.0;  // query heading minus centreline heading, in (-pi, pi], rad
  int segment = 0;             // index of the segment that holds s
};

struct TrackRegion {
  std::string name;
  double s_start = 0.0;  // m
  double s_end = 0.0;    // m
};

struct TrackGust {
  GustDef def;
  double center_s = 0.0;                                  // m, along the whole track
  Eigen::Vector2d direction_W = Eigen::Vector2d::Zero();  // unit vector the wind blows toward
};

struct TrackCone {
  double s = 0.0;
  double offset_m = 0.0;
  Eigen::Vector2d p_W = Eigen::Vector2d::Zero();
};

// An immutable track: the segment chain of a TrackDef laid out in the world, sampled at most
// `max_spacing_m` apart (samples fall on every segment boundary), with queries by arc length
// and by world point. Thread-safe for concurrent reads.
class Track {
 public:
  explicit Track(TrackDef def, double max_spacing_m = 0.1);
  static Track Load(const std::filesystem::path& file, double max_spacing_m = 0.1);

  const TrackDef& def() const { return def_; }
  double length() const { return length_; }
  const std::vector<CenterlinePoint>& samples() const { return samples_; }
  const std::vector<TrackRegion>& regions() const { return regions_; }
  const std::vector<TrackGust>& gusts() const { return gusts_; }
  const std::vector<TrackCone>& cones() const { return cones_; }
  double segment_start(int segment) const { return segment_s_[segment]; }

  // centreline at s, clamped to [0, length]; exact to quadrature accuracy between samples
  CenterlinePoint At(double s) const;
  int SegmentAt(double s) const;
  int RegionAt(double s) const;  // index into regions()
  double MuAt(double s) const;
  // wind velocity in W of all gusts at arc length s, m/s
  Eigen::Vector2d WindAt(double s) const;

  // Closest centreline point over the whole track (use for the first query of a run).
  TrackProjection Project(const Eigen::Vector2d& p_W, double heading) const;
  // Closest centreline point continuing from a previous answer `s_hint`: walks the centreline
  // from the hint to the nearest local minimum of the distance, so a point near a
  // self-approaching part of the track stays on the part it came from. Falls back to Project()
  // only when the hint is more than `kMaxHintWalk` away along the track.
  TrackProjection ProjectNear(const Eigen::Vector2d& p_W, double heading, double s_hint) const;

  static constexpr double kMaxHintWalk = 30.0;  // m

 private:
  int SampleIndexAt(double s) const;  // sample at or before s
  TrackProjection Refine(const Eigen::Vector2d& p_W, double heading, int chord) const;

  TrackDef def_;
  double length_ = 0.0;
  std::vector<double> segment_s_;  // start arc length of each segment (+ the end)
  std::vector<CenterlinePoint> samples_;
  std::vector<int> sample_segment_;  // segment of each sample
  std::vector<int> sample_lookup_;   // last sample at or before each kLookupBucket of s
  std::vector<TrackRegion> regions_;
  std::vector<int> segment_region_;
  std::vector<TrackGust> gusts_;
  std::vector<TrackCone> cones_;
  TrackGrid grid_;
};

// Wraps an angle to (-pi, pi].
double WrapAngle(double angle);

}  // namespace teleopsim::physics
