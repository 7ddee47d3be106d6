#include "app/timeseries_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "app/config_keys.h"
#include "app/vehicle_keys.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

constexpr double kRad = std::numbers::pi / 180.0;
constexpr double kKmh = 1.0 / 3.6;
// rows further apart than twice the speed's worth plus this are a reset: never blend across one
constexpr double kJumpSlack_m = 1.0;
constexpr double kTimeSlack_s = 1e-9;  // a solve logged at t (3 decimals) counts at t

struct Field {
  std::string_view text;
  int column = 1;  // 1-based character column where the field starts
};

// One CSV file being read: splits lines into fields and reports errors at their position.
class CsvCursor {
 public:
  CsvCursor(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  // The next line's fields; false at the end of the text.
  bool Next(std::vector<Field>* fields) {
    if (pos_ >= text_.size())
      return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos)
      end = text_.size();
    std::string_view line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    fields->clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::size_t stop = comma == std::string_view::npos ? line.size() : comma;
      fields->push_back({line.substr(start, stop - start), static_cast<int>(start) + 1});
      if (comma == std::string_view::npos)
        break;
      start = comma + 1;
    }
    return true;
  }

  [[noreturn]] void Fail(int column, const std::string& what) const {
    throw std::runtime_error(file_ + ":" + std::to_string(line_) + ":" + std::to_string(column) +
                             ": " + what);
  }

  double Number(const Field& f, std::string_view name) const {
    double value = 0.0;
    const char* end = f.text.data() + f.text.size();
    const auto [ptr, ec] = std::from_chars(f.text.data(), end, value);
    if (f.text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      Fail(f.column,
           "column '" + std::string(name) + "': '" + std::string(f.text) + "' is not a number");
    }
    return value;
  }

  // the index of every name in the header line
  std::vector<std::size_t> Header(const std::vector<std::string_view>& names,
                                  std::size_t* field_count) {
    std::vector<Field> fields;
    if (!Next(&fields))
      Fail(1, "the file is empty (no header line)");
    std::map<std::string_view, std::size_t> index;
    for (std::size_t i = 0; i < fields.size(); ++i) {
      index.emplace(fields[i].text, i);
    }
    std::vector<std::size_t> out;
    for (const std::string_view name : names) {
      const auto it = index.find(name);
      if (it == index.end())
        Fail(1, "the header has no column '" + std::string(name) + "'");
      out.push_back(it->second);
    }
    *field_count = fields.size();
    return out;
  }

  void ExpectFields(const std::vector<Field>& fields, std::size_t count) const {
    if (fields.size() != count) {
      Fail(1, "expected " + std::to_string(count) + " fields like the header, got " +
                  std::to_string(fields.size()));
    }
  }

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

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
const std::vector<std::string_view> kColumns = {"t",
                                                "region",
                                                "x",
                                                "y",
                                                "yaw",
                                                "v",
                                                "steer_wheel_deg",
                                                "road_wheel_deg",
                                                "cte",
                                                "tau1",
                                                "tau2_age",
                                                "x_del",
                                                "y_del",
                                                "yaw_del",
                                                "x_pred",
                                                "y_pred",
                                                "yaw_pred",
                                                "x_ref",
                                                "y_ref",
                                                "yaw_ref",
                                                "wind_mps"};

// a pose from three columns that are all empty (the mode has none) or all numbers
std::optional<control::Pose2> OptionalPose(const CsvCursor& csv, const std::vector<Field>& row,
                                           const std::vector<std::size_t>& at, int first) {
  const Field* f[3] = {&row[at[first]], &row[at[first + 1]], &row[at[first + 2]]};
  const int empty =
      (f[0]->text.empty() ? 1 : 0) + (f[1]->text.empty() ? 1 : 0) + (f[2]->text.empty() ? 1 : 0);
  if (empty == 3)
    return std::nullopt;
  return control::Pose2{csv.Number(*f[0], kColumns[first]), csv.Number(*f[1], kColumns[first + 1]),
                        csv.Number(*f[2], kColumns[first + 2])};
}

std::string ReadText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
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
  std::vector<Field> f;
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
    r.steer_wheel = num(kSteerWheel) * kRad;
    r.road_wheel = num(kRoadWheel) * kRad;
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
  const std::vector<std::size_t> at = csv.Header({"t", "path"}, &count);
  std::vector<NmpcSolve> solves;
  std::vector<Field> f;
  while (csv.Next(&f)) {
    if (f.size() == 1 && f[0].text.empty())
      continue;
    csv.ExpectFields(f, count);
    NmpcSolve solve;
    solve.t = csv.Number(f[at[0]], "t");
    if (!solves.empty() && solve.t < solves.back().t)
      csv.Fail(f[at[0]].column, "time " + std::string(f[at[0]].text) + " goes back");
    // "x:y;x:y;...", each pair checked where it stands
    const Field& path = f[at[1]];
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
      const Field x{pair.substr(0, colon), column};
      const Field y{pair.substr(colon + 1), column + static_cast<int>(colon) + 1};
      solve.path.push_back({csv.Number(x, "path"), csv.Number(y, "path"), 0.0});
      start = stop + 1;
    }
    solves.push_back(std::move(solve));
  }
  return solves;
}

RecordedRun RecordedRun::Read(const fs::path& dir) {
  if (!fs::is_directory(dir))
    throw std::runtime_error("run directory '" + dir.string() + "' does not exist");
  // summary.json is written last: without it the run did not finish
  const fs::path summary_file = dir / "summary.json";
  if (!fs::exists(summary_file)) {
    throw std::runtime_error("'" + dir.string() +
                             "' is not a finished run directory: summary.json is missing");
  }
  const fs::path config_file = dir / "config.resolved.toml";
  if (!fs::exists(config_file))
    throw std::runtime_error("cannot read " + config_file.string() + ": no such file");
  const Config config = ResolveWithVehicle(BuildSchema(), config_file, {});
  RecordedRun run(
      physics::Track::Load(config.GetPath("track.file"), config.GetFloat("track.sample_spacing_m")),
      VehicleParamsFrom(config));
  try {
    const nlohmann::json summary = nlohmann::json::parse(ReadText(summary_file));
    run.mode_ = summary.at("mode").get<std::string>();
    run.v_ref_mps_ = summary.at("speed_kmh").get<double>() * kKmh;
    run.track_name_ = summary.at("track").get<std::string>();
    run.vehicle_name_ = summary.at("vehicle").get<std::string>();
    run.sim_time_s_ = summary.at("sim_time_s").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(summary_file.string() + ": " + e.what());
  }
  const fs::path timeseries = dir / "timeseries.csv";
  run.rows_ = ParseTimeseries(ReadText(timeseries), timeseries.string());
  if (const fs::path nmpc = dir / "nmpc.csv"; fs::exists(nmpc))
    run.solves_ = ParseNmpc(ReadText(nmpc), nmpc.string());
  return run;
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
  const auto solve = std::upper_bound(solves_.begin(), solves_.end(), t + kTimeSlack_s,
                                      [](double time, const NmpcSolve& s) { return time < s.t; });
  if (solve != solves_.begin())
    f.nmpc_path = (solve - 1)->path;
  return f;
}

}  // namespace teleopsim::app
