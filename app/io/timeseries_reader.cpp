#include "app/io/timeseries_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "app/config/config_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/csv_cursor.h"
#include "app/io/run_csv.h"
#include "app/io/run_directory.h"
#include "physics/units.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

// rows further apart than twice the speed's worth plus this are a reset: never blend across one
constexpr double kJumpSlack_m = 1.0;
constexpr double kTimeSlack_s = 1e-9;  // a solve logged at t (3 decimals) counts at t

enum Column {
  kT,
  kRegion,
  kX,
  kY,
  kYaw,
  kV,
  kSteerWheel,
  kRoadWheel,
  kCte,
  kTau1,
  kTau2,
  kXDel,
  kXPred = kXDel + 3,
  kXRef = kXPred + 3,
  kWind = kXRef + 3,
};
// the columns read, in the order of Column, by their names in the schema
const std::vector<std::string_view> kColumns = [] {
  using C = TimeseriesColumn;
  std::vector<std::string_view> names;
  for (C c : {C::kT,
              C::kRegion,
              C::kX,
              C::kY,
              C::kYaw,
              C::kV,
              C::kSteerWheelDeg,
              C::kRoadWheelDeg,
              C::kCte,
              C::kTau1,
              C::kTau2Age,
              C::kXDel,
              C::kYDel,
              C::kYawDel,
              C::kXPred,
              C::kYPred,
              C::kYawPred,
              C::kXRef,
              C::kYRef,
              C::kYawRef,
              C::kWindMps})
    names.push_back(ColumnName(c));
  return names;
}();

// a pose from three columns that are all empty (the mode has none) or all numbers
std::optional<control::Pose2> OptionalPose(const CsvCursor& csv, const std::vector<CsvField>& row,
                                           const std::vector<std::size_t>& at, int first) {
  const CsvField* f[3] = {&row[at[first]], &row[at[first + 1]], &row[at[first + 2]]};
  const int empty =
      (f[0]->text.empty() ? 1 : 0) + (f[1]->text.empty() ? 1 : 0) + (f[2]->text.empty() ? 1 : 0);
  if (empty == 3)
    return std::nullopt;
  return control::Pose2{csv.Number(*f[0], kColumns[first]), csv.Number(*f[1], kColumns[first + 1]),
                        csv.Number(*f[2], kColumns[first + 2])};
}

bool Jumped(const TimeseriesRow& a, const TimeseriesRow& b) {
  const double step = std::hypot(b.X_WV.x - a.X_WV.x, b.X_WV.y - a.X_WV.y);
  const double drivable = 2.0 * std::max(std::abs(a.speed), std::abs(b.speed)) * (b.t - a.t);
  return step > drivable + kJumpSlack_m;
}

double Lerp(double a, double b, double alpha) {
  return a + alpha * (b - a);
}

}  // namespace

std::vector<TimeseriesRow> ParseTimeseries(const std::string& text, const std::string& file) {
  CsvCursor csv(text, file);
  std::size_t count = 0;
  const std::vector<std::size_t> at = csv.Header(kColumns, &count);
  std::vector<TimeseriesRow> rows;
  std::vector<CsvField> f;
  while (csv.Next(&f)) {
    if (f.size() == 1 && f[0].text.empty())
      continue;  // a blank line
    csv.ExpectFields(f, count);
    auto num = [&](int c) { return csv.Number(f[at[c]], kColumns[c]); };
    TimeseriesRow r;
    r.t = num(kT);
    if (!rows.empty() && !(r.t > rows.back().t))
      csv.Fail(f[at[kT]].column, "time " + std::string(f[at[kT]].text) + " does not increase");
    r.region = f[at[kRegion]].text;
    r.X_WV = {num(kX), num(kY), num(kYaw)};
    r.speed = num(kV);
    r.steer_wheel = num(kSteerWheel) * units::kRadPerDeg;
    r.road_wheel = num(kRoadWheel) * units::kRadPerDeg;
    r.cte = num(kCte);
    r.tau1 = num(kTau1);
    r.tau2 = num(kTau2);
    r.delayed = OptionalPose(csv, f, at, kXDel);
    r.predicted = OptionalPose(csv, f, at, kXPred);
    r.reference = OptionalPose(csv, f, at, kXRef);
    r.wind_across = num(kWind);
    rows.push_back(std::move(r));
  }
  if (rows.empty())
    csv.Fail(1, "no rows after the header");
  return rows;
}

std::vector<NmpcSolve> ParseNmpc(const std::string& text, const std::string& file) {
  CsvCursor csv(text, file);
  std::size_t count = 0;
  const std::vector<std::size_t> at = csv.Header({"t", "solve_ms", "path"}, &count);
  const std::optional<std::size_t> capacity_at = csv.OptionalColumn("lateral_capacity");
  std::vector<NmpcSolve> solves;
  std::vector<CsvField> f;
  while (csv.Next(&f)) {
    if (f.size() == 1 && f[0].text.empty())
      continue;
    csv.ExpectFields(f, count);
    NmpcSolve solve;
    solve.t = csv.Number(f[at[0]], "t");
    if (!solves.empty() && solve.t < solves.back().t)
      csv.Fail(f[at[0]].column, "time " + std::string(f[at[0]].text) + " goes back");
    solve.solve_ms = csv.Number(f[at[1]], "solve_ms");
    if (capacity_at) {
      // "inf": the run did not estimate grip (nmpc.estimate_grip = false)
      const CsvField& capacity = f[*capacity_at];
      solve.lateral_capacity = capacity.text == "inf" ? std::numeric_limits<double>::infinity()
                                                      : csv.Number(capacity, "lateral_capacity");
    }
    // "x:y;x:y;...", each pair checked where it stands
    const CsvField& path = f[at[2]];
    std::size_t start = 0;
    while (start < path.text.size()) {
      std::size_t stop = path.text.find(';', start);
      if (stop == std::string_view::npos)
        stop = path.text.size();
      const std::string_view pair = path.text.substr(start, stop - start);
      const std::size_t colon = pair.find(':');
      const int column = path.column + static_cast<int>(start);
      if (colon == std::string_view::npos)
        csv.Fail(column, "column 'path': '" + std::string(pair) + "' is not x:y");
      const CsvField x{pair.substr(0, colon), column};
      const CsvField y{pair.substr(colon + 1), column + static_cast<int>(colon) + 1};
      solve.path.push_back({csv.Number(x, "path"), csv.Number(y, "path"), 0.0});
      start = stop + 1;
    }
    solves.push_back(std::move(solve));
  }
  return solves;
}

RecordedRun RecordedRun::Read(const fs::path& dir) {
  VerifyRunDirectory(dir);  // complete, and its files as the run wrote them
  const fs::path summary_file = dir / "summary.json";
  const fs::path config_file = dir / "config.resolved.toml";
  const Config config = ResolveWithVehicle(BuildSchema(), config_file, {});
  RecordedRun run(
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m")),
      VehicleParamsFrom(config));
  try {
    const nlohmann::json summary = nlohmann::json::parse(ReadText(summary_file, "run summary"));
    run.mode_ = summary.at("mode").get<std::string>();
    run.v_ref_mps_ = summary.at("speed_kmh").get<double>() * units::kMpsPerKmh;
    run.track_name_ = summary.at("track").get<std::string>();
    run.vehicle_name_ = summary.at("vehicle").get<std::string>();
    run.sim_time_s_ = summary.at("sim_time_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_file.string() + ": " + e.what());
  }
  const fs::path timeseries = dir / "timeseries.csv";
  run.rows_ = ParseTimeseries(ReadText(timeseries, "timeseries"), timeseries.string());
  if (const fs::path nmpc = dir / "nmpc.csv"; fs::exists(nmpc))
    run.solves_ = ParseNmpc(ReadText(nmpc, "NMPC log"), nmpc.string());
  return run;
}

const NmpcSolve* RecordedRun::SolveAt(double t) const {
  const auto solve = std::upper_bound(solves_.begin(), solves_.end(), t + kTimeSlack_s,
                                      [](double time, const NmpcSolve& s) { return time < s.t; });
  return solve == solves_.begin() ? nullptr : &*(solve - 1);
}

std::optional<double> RecordedRun::SolveMsAt(double t) const {
  const NmpcSolve* solve = SolveAt(t);
  return solve != nullptr ? std::optional(solve->solve_ms) : std::nullopt;
}

FrameSample RecordedRun::SampleAt(double t) const {
  const auto next =
      std::upper_bound(rows_.begin(), rows_.end(), t,
                       [](double time, const TimeseriesRow& r) { return time < r.t; });
  // the row at or before t (the first row before it starts)
  const TimeseriesRow& a = next == rows_.begin() ? rows_.front() : *(next - 1);
  FrameSample f = a;
  f.t = t;
  f.v_ref = v_ref_mps_;
  if (next != rows_.begin() && next != rows_.end() && !Jumped(a, *next)) {
    const TimeseriesRow& b = *next;
    const double alpha = (t - a.t) / (b.t - a.t);
    f.X_WV.x = Lerp(a.X_WV.x, b.X_WV.x, alpha);
    f.X_WV.y = Lerp(a.X_WV.y, b.X_WV.y, alpha);
    f.X_WV.yaw = a.X_WV.yaw + alpha * physics::WrapAngle(b.X_WV.yaw - a.X_WV.yaw);
    f.speed = Lerp(a.speed, b.speed, alpha);
    f.steer_wheel = Lerp(a.steer_wheel, b.steer_wheel, alpha);
    f.road_wheel = Lerp(a.road_wheel, b.road_wheel, alpha);
    f.cte = Lerp(a.cte, b.cte, alpha);
    f.wind_across = Lerp(a.wind_across, b.wind_across, alpha);
  }
  if (const NmpcSolve* solve = SolveAt(t)) {
    f.nmpc_path = solve->path;
    f.lateral_capacity = solve->lateral_capacity;
  }
  return f;
}

}  // namespace teleopsim::app
