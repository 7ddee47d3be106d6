#include "physics/track_grid.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace teleopsim::physics {

double PointSegmentDistanceSquared(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                   const Eigen::Vector2d& b, double* t) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  double u = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  if (t != nullptr)
    *t = u;
  return (a + u * ab - p).squaredNorm();
}

TrackGrid::TrackGrid(const std::vector<Eigen::Vector2d>& points, double cell_m)
    : points_(points), cell_m_(cell_m) {
  Eigen::Vector2d lo = points_.front();
  Eigen::Vector2d hi = points_.front();
  for (const auto& p : points_) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  origin_ = lo;
  nx_ = static_cast<int>(std::floor((hi.x() - lo.x()) / cell_m_)) + 1;
  ny_ = static_cast<int>(std::floor((hi.y() - lo.y()) / cell_m_)) + 1;
  cells_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (int i = 0; i + 1 < static_cast<int>(points_.size()); ++i) {
    const Eigen::Vector2d a = points_[i].cwiseMin(points_[i + 1]) - origin_;
    const Eigen::Vector2d b = points_[i].cwiseMax(points_[i + 1]) - origin_;
    const int x0 = static_cast<int>(a.x() / cell_m_), x1 = static_cast<int>(b.x() / cell_m_);
    const int y0 = static_cast<int>(a.y() / cell_m_), y1 = static_cast<int>(b.y() / cell_m_);
    for (int y = y0; y <= std::min(y1, ny_ - 1); ++y) {
      for (int x = x0; x <= std::min(x1, nx_ - 1); ++x)
        cells_[y * nx_ + x].push_back(i);
    }
  }
}

double TrackGrid::ChordDistanceSquared(int chord, const Eigen::Vector2d& p) const {
  return PointSegmentDistanceSquared(p, points_[chord], points_[chord + 1], nullptr);
}

int TrackGrid::NearestChord(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d q = (p - origin_) / cell_m_;
  const int cx = static_cast<int>(std::floor(q.x()));
  const int cy = static_cast<int>(std::floor(q.y()));
  // rings of cells at Chebyshev distance r around the query cell; any chord beyond ring r is at
  // least r cells away, so the search stops once the best distance is within that bound
  const int max_ring =
      std::max({std::abs(cx), std::abs(cy), std::abs(nx_ - 1 - cx), std::abs(ny_ - 1 - cy)});
  double best = std::numeric_limits<double>::infinity();
  int best_chord = 0;
  for (int r = 0; r <= max_ring; ++r) {
    for (int y = cy - r; y <= cy + r; ++y) {
      if (y < 0 || y >= ny_)
        continue;
      const bool edge_row = (y == cy - r || y == cy + r);
      for (int x = cx - r; x <= cx + r; x += (edge_row ? 1 : 2 * r)) {
        if (x >= 0 && x < nx_) {
          for (int chord : cells_[y * nx_ + x]) {
            const double d = ChordDistanceSquared(chord, p);
            if (d < best || (d == best && chord < best_chord)) {
              best = d;
              best_chord = chord;
            }
          }
        }
        if (r == 0)
          break;
      }
    }
    const double bound = r * cell_m_;
    if (best <= bound * bound)
      break;
  }
  return best_chord;
}

}  // namespace teleopsim::physics
