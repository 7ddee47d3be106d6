#pragma once

#include <Eigen/Core>
#include <vector>

namespace teleopsim::physics {

// Uniform grid over the chords of a polyline for nearest-chord queries far from any hint.
class TrackGrid {
 public:
  TrackGrid() = default;
  TrackGrid(const std::vector<Eigen::Vector2d>& points, double cell_m);

  // index i of the chord [points[i], points[i+1]] closest to p
  int NearestChord(const Eigen::Vector2d& p) const;

 private:
  double ChordDistanceSquared(int chord, const Eigen::Vector2d& p) const;

  std::vector<Eigen::Vector2d> points_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double cell_m_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
  std::vector<std::vector<int>> cells_;  // chord indices per cell, row-major
};

// Squared distance from p to the segment [a, b] and the parameter t in [0, 1] of the closest point.
double PointSegmentDistanceSquared(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b, double* t);

}  // namespace teleopsim::physics
