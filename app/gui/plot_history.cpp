#include "app/gui/plot_history.h"

#include <cmath>

#include "physics/units.h"

namespace teleopsim::app::gui {

bool PlotHistory::Due(double t) const {
  return points_.empty() || t >= points_.back().t + 1.0 / kRate_hz - 1e-9;
}

void PlotHistory::Add(const FrameSample& sample, std::optional<double> solve_ms) {
  if (!points_.empty() && sample.t < points_.back().t)
    points_.clear();
  if (!Due(sample.t))
    return;
  Point p;
  p.t = sample.t;
  p.cte_m = static_cast<float>(sample.cte);
  p.speed_kmh = static_cast<float>(sample.speed * units::kKmhPerMps);
  p.v_ref_kmh = static_cast<float>(sample.v_ref * units::kKmhPerMps);
  p.steer_deg = static_cast<float>(sample.steer_wheel * units::kDegPerRad);
  if (!points_.empty()) {
    const Point& last = points_.back();
    p.steer_rate_dps = static_cast<float>((p.steer_deg - last.steer_deg) / (p.t - last.t));
  }
  p.tau1_ms = static_cast<float>(sample.tau1 * 1000.0);
  p.tau2_ms = static_cast<float>(sample.tau2 * 1000.0);
  p.solve_ms = static_cast<float>(solve_ms.value_or(0.0));
  if (sample.lateral_capacity && std::isfinite(*sample.lateral_capacity))
    p.grip_mps2 = static_cast<float>(*sample.lateral_capacity);
  points_.push_back(p);
  while (points_.front().t < p.t - kSpan_s)
    points_.pop_front();
}

std::vector<float> PlotHistory::Channel(float Point::*member) const {
  std::vector<float> out;
  out.reserve(points_.size());
  for (const Point& p : points_)
    out.push_back(p.*member);
  return out;
}

}  // namespace teleopsim::app::gui
