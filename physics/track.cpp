#include "physics/track.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace teleopsim::physics {
namespace {

constexpr double kGridCell = 2.0;  // m; ~20 samples per cell at the default spacing
constexpr int kNewtonIterations = 3;

// 4-point Gauss-Legendre nodes and weights on [0, 1]: exact for the heading polynomial's
// cos/sin over a 0.1 m step to ~1e-16 m.
constexpr std::array<double, 4> kGaussNode = {0.0694318442029737, 0.3300094782075719,
                                              0.6699905217924281, 0.9305681557970263};
constexpr std::array<double, 4> kGaussWeight = {0.1739274225687269, 0.3260725774312731,
                                                0.3260725774312731, 0.1739274225687269};

// Advances a centreline point by du along its own clothoid (constant sharpness).
CenterlinePoint Advance(const CenterlinePoint& from, double du) {
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < kGaussNode.size(); ++k) {
    const double u = kGaussNode[k] * du;
    const double h = from.heading + from.curvature * u + 0.5 * from.sharpness * u * u;
    dp += kGaussWeight[k] * Eigen::Vector2d(std::cos(h), std::sin(h));
  }
  CenterlinePoint to = from;
  to.s = from.s + du;
  to.p_W = from.p_W + du * dp;
  to.heading = from.heading + from.curvature * du + 0.5 * from.sharpness * du * du;
  to.curvature = from.curvature + from.sharpness * du;
  return to;
}

Eigen::Vector2d LeftNormal(double heading) {
  return {-std::sin(heading), std::cos(heading)};
}

}  // namespace

double WrapAngle(double angle) {
  angle = std::remainder(angle, 2.0 * std::numbers::pi);
  return angle <= -std::numbers::pi ? angle + 2.0 * std::numbers::pi : angle;
}

Track::Track(TrackDef def, double max_spacing_m) : def_(std::move(def)) {
  if (!(max_spacing_m > 0.0))
    throw TrackError("track sample spacing must be > 0");
  CenterlinePoint cursor;
  cursor.p_W = {def_.start_x_m, def_.start_y_m};
  cursor.heading = def_.start_heading_rad;

  // lay out the segments: every boundary is a sample, the spacing within a segment is uniform
  for (std::size_t i = 0; i < def_.segments.size(); ++i) {
    const SegmentDef& seg = def_.segments[i];
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / max_spacing_m - 1e-9)));
    const double h = seg.length_m / n;
    segment_s_.push_back(cursor.s);
    segment_first_sample_.push_back(static_cast<int>(samples_.size()));
    cursor.curvature = seg.curvature_start;
    cursor.sharpness = (seg.curvature_end - seg.curvature_start) / seg.length_m;
    const double s0 = cursor.s;
    const CenterlinePoint start = cursor;
    for (int k = 0; k < n; ++k) {
      samples_.push_back(cursor);
      cursor = Advance(cursor, h);
      // pin arc length and curvature to the segment's closed form to avoid drift
      cursor.s = s0 + (k + 1) * h;
      cursor.curvature = start.curvature + start.sharpness * (k + 1) * h;
    }
    cursor.s = s0 + seg.length_m;
    cursor.curvature = seg.curvature_end;
  }
  length_ = cursor.s;
  segment_s_.push_back(length_);
  cursor.sharpness = 0.0;
  samples_.push_back(cursor);

  // regions, in order, each a run of segments
  for (std::size_t i = 0; i < def_.segments.size(); ++i) {
    const std::string& name = def_.segments[i].region;
    if (regions_.empty() || regions_.back().name != name) {
      regions_.push_back({name, segment_s_[i], segment_s_[i]});
    }
    regions_.back().s_end = segment_s_[i + 1];
    segment_region_.push_back(static_cast<int>(regions_.size()) - 1);
  }

  // gusts and cones in world coordinates
  for (std::size_t i = 0; i < def_.segments.size(); ++i) {
    const SegmentDef& seg = def_.segments[i];
    if (seg.gust) {
      TrackGust g{*seg.gust, segment_s_[i] + seg.gust->center_m, {}};
      // blowing from the left means toward the road's right
      g.direction_W = -seg.gust->from_side * LeftNormal(At(g.center_s).heading);
      gusts_.push_back(g);
    }
    for (const ConeDef& c : seg.cones) {
      const CenterlinePoint at = At(segment_s_[i] + c.s_m);
      cones_.push_back({at.s, c.offset_m, at.p_W + c.offset_m * LeftNormal(at.heading)});
    }
  }

  std::vector<Eigen::Vector2d> points;
  points.reserve(samples_.size());
  for (const auto& sample : samples_)
    points.push_back(sample.p_W);
  grid_ = TrackGrid(points, kGridCell);
}

Track Track::Load(const std::filesystem::path& file, double max_spacing_m) {
  return Track(LoadTrackDef(file), max_spacing_m);
}

int Track::SegmentAt(double s) const {
  // segment_s_ has one more entry than there are segments: the end of the track
  const auto it = std::upper_bound(segment_s_.begin(), segment_s_.end() - 1, s);
  return std::clamp(static_cast<int>(it - segment_s_.begin()) - 1, 0,
                    static_cast<int>(def_.segments.size()) - 1);
}

int Track::SampleIndexAt(double s) const {
  const int seg = SegmentAt(s);
  const int first = segment_first_sample_[seg];
  const int last = seg + 1 < static_cast<int>(segment_first_sample_.size())
                       ? segment_first_sample_[seg + 1] - 1
                       : static_cast<int>(samples_.size()) - 2;
  const double h = samples_[first + 1].s - samples_[first].s;
  const int k = static_cast<int>(std::floor((s - segment_s_[seg]) / h));
  return std::clamp(first + k, first, last);
}

CenterlinePoint Track::At(double s) const {
  s = std::clamp(s, 0.0, length_);
  const CenterlinePoint& from = samples_[SampleIndexAt(s)];
  return Advance(from, s - from.s);
}

int Track::RegionAt(double s) const {
  return segment_region_[SegmentAt(s)];
}

double Track::MuAt(double s) const {
  return def_.segments[SegmentAt(s)].mu;
}

Eigen::Vector2d Track::WindAt(double s) const {
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  for (const TrackGust& g : gusts_) {
    const double u = g.def.base_mps + (g.def.peak_mps - g.def.base_mps) *
                                          std::exp(-std::abs(s - g.center_s) / g.def.length_m);
    v += u * g.direction_W;
  }
  return v;
}

TrackProjection Track::Refine(const Eigen::Vector2d& p_W, double heading, int chord) const {
  double t = 0.0;
  PointSegmentDistanceSquared(p_W, samples_[chord].p_W, samples_[chord + 1].p_W, &t);
  double s = samples_[chord].s + t * (samples_[chord + 1].s - samples_[chord].s);
  // Newton on the exact curve: the residual is the along-track component of the offset
  CenterlinePoint c = At(s);
  for (int i = 0; i < kNewtonIterations; ++i) {
    const Eigen::Vector2d e = p_W - c.p_W;
    const Eigen::Vector2d tangent(std::cos(c.heading), std::sin(c.heading));
    const double denom = std::max(0.1, 1.0 - c.curvature * e.dot(LeftNormal(c.heading)));
    const double step = e.dot(tangent) / denom;
    s = std::clamp(s + step, 0.0, length_);
    c = At(s);
    if (std::abs(step) < 1e-12)
      break;
  }
  TrackProjection out;
  out.s = s;
  out.lateral_m = (p_W - c.p_W).dot(LeftNormal(c.heading));
  out.heading_error = WrapAngle(heading - c.heading);
  out.segment = SegmentAt(s);
  return out;
}

TrackProjection Track::Project(const Eigen::Vector2d& p_W, double heading) const {
  return Refine(p_W, heading, grid_.NearestChord(p_W));
}

TrackProjection Track::ProjectNear(const Eigen::Vector2d& p_W, double heading,
                                   double s_hint) const {
  const int chords = static_cast<int>(samples_.size()) - 1;
  auto dist = [&](int i) {
    return PointSegmentDistanceSquared(p_W, samples_[i].p_W, samples_[i + 1].p_W, nullptr);
  };
  int best = std::min(SampleIndexAt(s_hint), chords - 1);
  double best_d = dist(best);
  const double hint_s = samples_[best].s;
  // descend along the track in whichever direction the distance falls, within the walk limit
  for (int dir : {+1, -1}) {
    for (int i = best + dir; i >= 0 && i < chords; i += dir) {
      if (std::abs(samples_[i].s - hint_s) > kMaxHintWalk)
        return Project(p_W, heading);
      const double d = dist(i);
      if (d >= best_d)
        break;
      best = i;
      best_d = d;
    }
  }
  return Refine(p_W, heading, best);
}

}  // namespace teleopsim::physics
