#include "app/sim/region_rules.h"

#include <algorithm>
#include <cmath>

#include "physics/units.h"

namespace teleopsim::app {

namespace {

constexpr double kStallGain_m = 0.5;   // m of track a car must gain within reset.stall_time_s
constexpr double kEndMargin_m = 0.05;  // m before the end of the track that counts as arrived

double EndOf(const physics::Track& track, const RunSettings& settings) {
  const double end_s =
      settings.end_s > 0.0 ? std::min(settings.end_s, track.length()) : track.length();
  return end_s - kEndMargin_m;
}

}  // namespace

void RegionRules::Accumulator::Add(double cte, double heading_err, double speed, double dt) {
  cte2_dt += cte * cte * dt;
  speed_dt += speed * dt;
  time += dt;
  max_cte = std::max(max_cte, std::abs(cte));
  max_heading = std::max(max_heading, std::abs(heading_err));
}

RegionMetrics RegionRules::Accumulator::Finish(const std::string& name, bool reset) const {
  RegionMetrics m;
  m.region = name;
  m.rms_cte_m = time > 0.0 ? std::sqrt(cte2_dt / time) : 0.0;
  m.max_cte_m = max_cte;
  m.max_heading_err_rad = max_heading;
  m.time_s = time;
  m.mean_speed_mps = time > 0.0 ? speed_dt / time : 0.0;
  m.reset = reset;
  return m;
}

RegionRules::RegionRules(const physics::Track& track, const RunSettings& settings)
    : track_(track),
      end_s_(EndOf(track, settings)),
      reset_cte_m_(settings.reset_cte_m),
      reset_heading_deg_(settings.reset_heading_deg),
      lost_cte_m_(settings.lost_cte_m),
      stall_time_s_(settings.stall_time_s),
      accumulators_(track.regions().size()),
      region_reset_(track.regions().size(), false) {}

void RegionRules::Placed(double s, double t) {
  progress_s_ = s;
  progress_t_ = t;
}

RegionRules::Verdict RegionRules::Check(const physics::TrackProjection& proj, double t,
                                        double speed, double dt) {
  const int region = track_.RegionAt(proj.s);
  const int last = static_cast<int>(track_.regions().size()) - 1;
  if (proj.s > progress_s_ + kStallGain_m) {
    progress_s_ = proj.s;
    progress_t_ = t;
  }
  // a car that stopped making progress is as lost as one off the track: its region ends
  const bool stalled = stall_time_s_ > 0.0 && t - progress_t_ > stall_time_s_;
  const bool lost = std::abs(proj.lateral_m) > lost_cte_m_ || stalled;
  const bool arrived = proj.s >= end_s_ && !lost;
  bool reset = false;
  if (region > furthest_region_ || lost || arrived) {
    // leaving furthest_region_ (for the next one or at the end): past the thresholds, or lost,
    // it ends in a reset, counted wherever it happens
    const Accumulator& a = accumulators_[furthest_region_];
    reset =
        a.max_cte > reset_cte_m_ || a.max_heading * units::kDegPerRad > reset_heading_deg_ || lost;
    if (reset) {
      region_reset_[furthest_region_] = true;
      ++resets_;
    }
  }
  if (arrived) {
    accumulators_[region].Add(proj.lateral_m, proj.heading_error, speed, dt);
    lap_.Add(proj.lateral_m, proj.heading_error, speed, dt);
    return {.over = true, .finished = true, .restart_s = std::nullopt};
  }
  if (reset) {
    const int next = furthest_region_ + 1;
    if (next > last)
      return {.over = true, .finished = false, .restart_s = std::nullopt};
    furthest_region_ = next;
    return {.over = false, .finished = false, .restart_s = track_.regions()[next].s_start};
  }
  furthest_region_ = std::max(furthest_region_, region);
  accumulators_[region].Add(proj.lateral_m, proj.heading_error, speed, dt);
  lap_.Add(proj.lateral_m, proj.heading_error, speed, dt);
  return {};
}

std::vector<RegionMetrics> RegionRules::Regions() const {
  std::vector<RegionMetrics> regions;
  for (std::size_t r = 0; r < track_.regions().size(); ++r) {
    regions.push_back(accumulators_[r].Finish(track_.regions()[r].name, region_reset_[r]));
  }
  return regions;
}

RegionMetrics RegionRules::Lap() const {
  return lap_.Finish("lap", resets_ > 0);
}

}  // namespace teleopsim::app
