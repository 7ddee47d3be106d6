#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "physics/steer_rate.h"
#include "physics/track.h"

namespace teleopsim::app {

// The `teleopsim track` report: the sampled centreline, the regions, and the steering-wheel rate
// the track asks for at each speed (paper fig:10_steerRateRequirement).
struct TrackReport {
  std::string centerline_csv;  // s,x,y,heading,curvature,region,mu
  std::string regions_csv;     // region,s_start,s_end
  std::string steer_rate_csv;  // s,region,speed_kmh,steer_rate_dps
  std::string track_json;      // length, regions, max requirement per region and speed
};

TrackReport BuildTrackReport(const physics::Track& track, const physics::SteerRateParams& params,
                             const std::vector<double>& speeds_kmh);

// Writes the report's four files into `dir`, each atomically.
void WriteTrackReport(const TrackReport& report, const std::filesystem::path& dir);

}  // namespace teleopsim::app
