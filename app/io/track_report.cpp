#include "app/io/track_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

#include "app/io/atomic_file.h"
#include "physics/units.h"

namespace teleopsim::app {
namespace {

// printf into a std::string (GCC 12 has no <format>)
template <typename... Args>
void Append(std::string& out, const char* format, Args... args) {
  char buffer[256];
  const int n = std::snprintf(buffer, sizeof buffer, format, args...);
  out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

TrackReport BuildTrackReport(const physics::Track& track, const physics::SteerRateParams& params,
                             const std::vector<double>& speeds_kmh) {
  TrackReport report;
  const auto& regions = track.regions();

  report.centerline_csv = "s,x,y,heading,curvature,region,mu\n";
  report.steer_rate_csv = "s,region,speed_kmh,steer_rate_dps\n";
  for (const physics::CenterlinePoint& p : track.samples()) {
    const char* region = regions[track.RegionAt(p.s)].name.c_str();
    Append(report.centerline_csv, "%.4f,%.6f,%.6f,%.8f,%.9g,%s,%.4g\n", p.s, p.p_W.x(), p.p_W.y(),
           physics::WrapAngle(p.heading), p.curvature, region, track.MuAt(p.s));
    const double gradient = physics::SteeringWheelGradient(p, params);
    for (double v : speeds_kmh) {
      Append(report.steer_rate_csv, "%.4f,%s,%g,%.4f\n", p.s, region, v,
             physics::SteerRateRequirement(gradient, v * units::kMpsPerKmh));
    }
  }

  report.regions_csv = "region,s_start,s_end\n";
  nlohmann::ordered_json json;
  json["name"] = track.def().name;
  json["file"] = track.def().source.string();
  json["length_m"] = track.length();
  json["width_m"] = track.def().width_m;
  json["steer_rate_limit_dps"] = params.limit_dps;
  json["wheelbase_m"] = params.wheelbase_m;
  json["steer_ratio"] = params.steer_ratio;
  json["speeds_kmh"] = speeds_kmh;
  json["regions"] = nlohmann::ordered_json::array();
  for (const physics::TrackRegion& r : regions) {
    Append(report.regions_csv, "%s,%.4f,%.4f\n", r.name.c_str(), r.s_start, r.s_end);
    const double gradient = physics::MaxSteeringWheelGradient(track, r.s_start, r.s_end, params);
    nlohmann::ordered_json region;
    region["name"] = r.name;
    region["s_start"] = r.s_start;
    region["s_end"] = r.s_end;
    double mu_min = 10.0;
    for (const physics::CenterlinePoint& p : track.samples()) {
      if (p.s >= r.s_start && p.s < r.s_end)
        mu_min = std::min(mu_min, track.MuAt(p.s));
    }
    region["mu_min"] = mu_min;
    region["max_steer_gradient_deg_per_m"] = gradient;
    nlohmann::ordered_json by_speed = nlohmann::ordered_json::array();
    for (double v : speeds_kmh) {
      const double rate = physics::SteerRateRequirement(gradient, v * units::kMpsPerKmh);
      by_speed.push_back({{"speed_kmh", v},
                          {"max_steer_rate_dps", rate},
                          {"over_limit", rate > params.limit_dps}});
    }
    region["max_steer_rate"] = by_speed;
    json["regions"].push_back(region);
  }
  json["cones"] = track.cones().size();
  json["gusts"] = nlohmann::ordered_json::array();
  for (const physics::TrackGust& g : track.gusts()) {
    json["gusts"].push_back({{"region", regions[track.RegionAt(g.center_s)].name},
                             {"center_s", g.center_s},
                             {"peak_mps", g.def.peak_mps},
                             {"length_m", g.def.length_m},
                             {"from", g.def.from_side > 0 ? "left" : "right"}});
  }
  report.track_json = json.dump(2) + "\n";
  return report;
}

void WriteTrackReport(const TrackReport& report, const std::filesystem::path& dir) {
  WriteFileAtomic(dir / "centerline.csv", report.centerline_csv);
  WriteFileAtomic(dir / "regions.csv", report.regions_csv);
  WriteFileAtomic(dir / "steer_rate.csv", report.steer_rate_csv);
  WriteFileAtomic(dir / "track.json", report.track_json);
}

}  // namespace teleopsim::app
