#pragma once

#include <deque>
#include <optional>
#include <vector>

#include "app/sim/closed_loop.h"

namespace teleopsim::app::gui {

// The signals the GUI plots, sampled on a fixed simulated-time grid (kRate_hz) over the last
// kSpan_s. Fed in time order from a live run or a recorded one; a sample earlier than the
// newest one (a scrub backwards) starts the history afresh.
class PlotHistory {
 public:
  static constexpr double kRate_hz = 50.0;
  static constexpr double kSpan_s = 20.0;

  struct Point {
    double t = 0.0;               // s
    float cte_m = 0.0F;           // cross-track error, left positive
    float speed_kmh = 0.0F;       // actual speed
    float v_ref_kmh = 0.0F;       // V_ref
    float steer_deg = 0.0F;       // steering-wheel angle, left positive
    float steer_rate_dps = 0.0F;  // steering-wheel rate, deg/s
    float tau1_ms = 0.0F;         // uplink transit of the command in use
    float tau2_ms = 0.0F;         // age of the frame the operator sees
    float solve_ms = 0.0F;        // the latest NMPC solve's time (SRPT), 0 otherwise
    float grip_mps2 = 0.0F;       // the NMPC's grip estimate (SRPT), 0 otherwise or when off
  };

  // Adds `sample` when the grid point after the newest one is due; `solve_ms` is the newest
  // solve time (ms) or nullopt when the mode has no NMPC.
  void Add(const FrameSample& sample, std::optional<double> solve_ms);
  void Clear() { points_.clear(); }
  // Whether a sample at t would be added (the next grid point is due, or the history is empty).
  bool Due(double t) const;

  bool empty() const { return points_.empty(); }
  const std::deque<Point>& points() const { return points_; }
  // One channel, oldest first, for ImGui::PlotLines.
  std::vector<float> Channel(float Point::*member) const;

 private:
  std::deque<Point> points_;
};

}  // namespace teleopsim::app::gui
