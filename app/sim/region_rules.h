#pragma once
// The run's per-region metrics and the rules that end a region early (docs/design.md sections 8.2
// and 8.3): the reset thresholds, the lost car (off the line or stalled), the restart at the
// next region's start, and the end of the run.

#include <optional>
#include <string>
#include <vector>

#include "app/sim/closed_loop.h"
#include "app/sim/run_settings.h"
#include "physics/track.h"

namespace teleopsim::app {

// One accumulator per region and one for the lap, the regions that ended in a reset and the
// stall clock. The closed loop asks it after every plant step and places the car where it says.
class RegionRules {
 public:
  // The track must outlive the rules.
  RegionRules(const physics::Track& track, const RunSettings& settings);

  // What one step's rules decided.
  struct Verdict {
    bool over = false;      // the run is over: the car reached the end, or was lost in the last
                            // region it had to drive
    bool finished = false;  // over at the end of the track: every region driven
    std::optional<double> restart_s;  // a region ended in a reset: place the car here
  };

  // The car was placed at arc length s at time t (the start or a restart): the stall clock
  // starts over.
  void Placed(double s, double t);
  // The rules for the car at `proj` after the step ending at t, then the step's metrics at its
  // speed over dt; a step that ends in a reset counts for no region (the car is moved, or lost
  // for good in the last region). Arriving at the end leaves the last region like any other:
  // its thresholds are checked and a reset there is counted.
  Verdict Check(const physics::TrackProjection& proj, double t, double speed, double dt);

  std::vector<RegionMetrics> Regions() const;  // in track order
  RegionMetrics Lap() const;                   // the whole run, region "lap"
  int resets() const { return resets_; }

 private:
  // running sums of one region's metrics
  struct Accumulator {
    double cte2_dt = 0.0, speed_dt = 0.0, time = 0.0, max_cte = 0.0, max_heading = 0.0;
    void Add(double cte, double heading_err, double speed, double dt);
    RegionMetrics Finish(const std::string& name, bool reset) const;
  };

  const physics::Track& track_;
  const double end_s_;  // the arc length that counts as arrived
  const double reset_cte_m_, reset_heading_deg_, lost_cte_m_, stall_time_s_;
  // the stall rule: the furthest arc length reached and when it was last passed by kStallGain_m
  double progress_s_ = 0.0;
  double progress_t_ = 0.0;
  int furthest_region_ = 0;
  std::vector<Accumulator> accumulators_;
  std::vector<bool> region_reset_;
  Accumulator lap_;
  int resets_ = 0;
};

}  // namespace teleopsim::app
