#include "physics/track.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace teleopsim::physics {
namespace {

constexpr double kGridCell = 2.0;       // m; ~20 samples per cell at the default spacing
constexpr double kLookupBucket = 0.05;  // m; arc-length buckets of the sample index
constexpr int kNewtonIterations = 4;
constexpr double kNewtonFinalStep = 1e-6;  // m; the next step would be ~1e-13 m
constexpr double kSeriesMaxDelta = 0.25;   // rad; the 8th-order series errs < 1e-10 below it

// 4-point Gauss-Legendre nodes and weights on [0, 1]: exact for the heading polynomial's
// cos/sin over a 0.1 m step to ~1e-16 m.
constexpr std::array<double, 4> kGaussNode = {0.0694318442029737, 0.3300094782075719,
                                              0.6699905217924281, 0.9305681557970263};
constexpr std::array<double, 4> kGaussWeight = {0.1739274225687269, 0.3260725774312731,
                                                0.3260725774312731, 0.1739274225687269};

// Direction at heading h0 + delta from the unit tangent (cos h0, sin h0). Over one sample step
// delta is small, so a short series replaces the trigonometric calls (the hot path of every
// projection); larger turns fall back to cos/sin.
Eigen::Vector2d Rotate(const Eigen::Vector2d& tangent, double heading, double delta) {
  if (std::abs(delta) > kSeriesMaxDelta) {
    return {std::cos(heading + delta), std::sin(heading + delta)};
  }
  const double d2 = delta * delta;
  // Horner form with reciprocal constants: divisions would dominate the cost
  constexpr double k2 = 1.0 / 2.0, k12 = 1.0 / 12.0, k30 = 1.0 / 30.0, k56 = 1.0 / 56.0;
  constexpr double k6 = 1.0 / 6.0, k20 = 1.0 / 20.0, k42 = 1.0 / 42.0;
  const double c = 1.0 - d2 * k2 * (1.0 - d2 * k12 * (1.0 - d2 * k30 * (1.0 - d2 * k56)));
  const double sn = delta * (1.0 - d2 * k6 * (1.0 - d2 * k20 * (1.0 - d2 * k42)));
  return {tangent.x() * c - tangent.y() * sn, tangent.y() * c + tangent.x() * sn};
}

// Advances a centreline point by du along its own clothoid (constant sharpness).
CenterlinePoint Advance(const CenterlinePoint& from, double du) {
  Eigen::Vector2d dp = Eigen::Vector2d::Zero();
  for (std::size_t k = 0; k < kGaussNode.size(); ++k) {
    const double u = kGaussNode[k] * du;
    const double delta = from.curvature * u + 0.5 * from.sharpness * u * u;
    dp += kGaussWeight[k] * Rotate(from.tangent_W, from.heading, delta);
  }
  const double delta = from.curvature * du + 0.5 * from.sharpness * du * du;
  CenterlinePoint to = from;
  to.s = from.s + du;
  to.p_W = from.p_W + du * dp;
  to.tangent_W = Rotate(from.tangent_W, from.heading, delta);
  to.heading = from.heading + delta;
  to.curvature = from.curvature + from.sharpness * du;
  return to;
}

Eigen::Vector2d LeftOf(const Eigen::Vector2d& tangent) {
  return {-tangent.y(), tangent.x()};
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
  cursor.tangent_W = {std::cos(cursor.heading), std::sin(cursor.heading)};

  // lay out the segments: every boundary is a sample, the spacing within a segment is uniform
  for (std::size_t i = 0; i < def_.segments.size(); ++i) {
    const SegmentDef& seg = def_.segments[i];
    const int n = std::max(1, static_cast<int>(std::ceil(seg.length_m / max_spacing_m - 1e-9)));
    const double h = seg.length_m / n;
    segment_s_.push_back(cursor.s);
    cursor.curvature = seg.curvature_start;
    cursor.sharpness = (seg.curvature_end - seg.curvature_start) / seg.length_m;
    const double s0 = cursor.s;
    const CenterlinePoint start = cursor;
    for (int k = 0; k < n; ++k) {
      samples_.push_back(cursor);
      sample_segment_.push_back(static_cast<int>(i));
      cursor = Advance(cursor, h);
      // pin arc length, curvature and tangent to their closed forms to avoid drift
      cursor.s = s0 + (k + 1) * h;
      cursor.curvature = start.curvature + start.sharpness * (k + 1) * h;
      cursor.tangent_W = {std::cos(cursor.heading), std::sin(cursor.heading)};
    }
    cursor.s = s0 + seg.length_m;
    cursor.curvature = seg.curvature_end;
  }
  length_ = cursor.s;
  segment_s_.push_back(length_);
  cursor.sharpness = 0.0;
  samples_.push_back(cursor);
  sample_segment_.push_back(static_cast<int>(def_.segments.size()) - 1);
  sample_lookup_.resize(static_cast<std::size_t>(length_ / kLookupBucket) + 1);
  for (std::size_t k = 0, i = 0; k < sample_lookup_.size(); ++k) {
    while (i + 1 < samples_.size() && samples_[i + 1].s <= static_cast<double>(k) * kLookupBucket)
      ++i;
    sample_lookup_[k] = static_cast<int>(i);
  }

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
      g.direction_W = -seg.gust->from_side * LeftOf(At(g.center_s).tangent_W);
      gusts_.push_back(g);
    }
    for (const ConeDef& c : seg.cones) {
      const CenterlinePoint at = At(segment_s_[i] + c.s_m);
      cones_.push_back({at.s, c.offset_m, at.p_W + c.offset_m * LeftOf(at.tangent_W)});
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
  return sample_segment_[SampleIndexAt(s)];
}

int Track::SampleIndexAt(double s) const {
  s = std::clamp(s, 0.0, length_);
  const auto bucket =
      std::min(static_cast<std::size_t>(s / kLookupBucket), sample_lookup_.size() - 1);
  int i = sample_lookup_[bucket];
  // the last sample is the end point: a query at the end uses the step before it
  const int last = static_cast<int>(samples_.size()) - 2;
  while (i < last && samples_[i + 1].s <= s)
    ++i;
  return i;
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
  // Newton on the exact curve: the residual is the along-track component of the offset. Once a
  // step is below kNewtonFinalStep the last one is taken without re-evaluating the curve: the
  // lateral offset is stationary in s there and the heading moves by curvature * step.
  CenterlinePoint c = At(s);
  double last_step = 0.0;
  for (int i = 0; i < kNewtonIterations; ++i) {
    const Eigen::Vector2d e = p_W - c.p_W;
    const double denom = std::max(0.1, 1.0 - c.curvature * e.dot(LeftOf(c.tangent_W)));
    const double step = std::clamp(s + e.dot(c.tangent_W) / denom, 0.0, length_) - s;
    if (std::abs(step) < kNewtonFinalStep) {
      last_step = step;
      break;
    }
    s += step;
    c = At(s);
  }
  TrackProjection out;
  out.s = s + last_step;
  out.lateral_m = (p_W - c.p_W).dot(LeftOf(c.tangent_W));
  out.heading_error = WrapAngle(heading - (c.heading + c.curvature * last_step));
  out.segment = SegmentAt(out.s);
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
