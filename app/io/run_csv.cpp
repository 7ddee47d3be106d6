#include "app/io/run_csv.h"

#include <array>
#include <cstdio>
#include <optional>
#include <variant>

#include "physics/units.h"

namespace teleopsim::app {
namespace {

using units::kDegPerRad;

// A cell: empty (a pose the mode does not have), a number in the column's format, or text.
using Cell = std::variant<std::monostate, double, const std::string*>;

struct Column {
  TimeseriesColumn id;
  std::string_view name;
  const char* format;  // printf conversion of the cell
  Cell (*cell)(const TimeseriesSample&);
};

Cell Part(const std::optional<control::Pose2>& pose, double control::Pose2::*part) {
  return pose ? Cell((*pose).*part) : Cell();
}

using C = TimeseriesColumn;
using S = TimeseriesSample;
using control::Pose2;
constexpr std::array<Column, static_cast<std::size_t>(C::kCount)> kColumns = {{
    {C::kT, "t", "%.3f", [](const S& r) -> Cell { return r.t; }},
    {C::kS, "s", "%.4f", [](const S& r) -> Cell { return r.s; }},
    {C::kRegion, "region", "%s", [](const S& r) -> Cell { return &r.region; }},
    {C::kX, "x", "%.5f", [](const S& r) -> Cell { return r.x; }},
    {C::kY, "y", "%.5f", [](const S& r) -> Cell { return r.y; }},
    {C::kZ, "z", "%.5f", [](const S& r) -> Cell { return r.z; }},
    {C::kRoll, "roll", "%.6f", [](const S& r) -> Cell { return r.roll; }},
    {C::kPitch, "pitch", "%.6f", [](const S& r) -> Cell { return r.pitch; }},
    {C::kYaw, "yaw", "%.6f", [](const S& r) -> Cell { return r.yaw; }},
    {C::kV, "v", "%.5f", [](const S& r) -> Cell { return r.v; }},
    {C::kSteerWheelDeg, "steer_wheel_deg", "%.4f",
     [](const S& r) -> Cell { return r.steer_wheel * kDegPerRad; }},
    {C::kRoadWheelDeg, "road_wheel_deg", "%.5f",
     [](const S& r) -> Cell { return r.road_wheel * kDegPerRad; }},
    {C::kCte, "cte", "%.5f", [](const S& r) -> Cell { return r.cte; }},
    {C::kHeadingErr, "heading_err", "%.6f", [](const S& r) -> Cell { return r.heading_err; }},
    {C::kTau1, "tau1", "%.4f", [](const S& r) -> Cell { return r.tau1; }},
    {C::kTau2Transit, "tau2_transit", "%.4f", [](const S& r) -> Cell { return r.tau2_transit; }},
    {C::kTau2Age, "tau2_age", "%.4f", [](const S& r) -> Cell { return r.tau2_age; }},
    {C::kXDel, "x_del", "%.5f", [](const S& r) { return Part(r.delayed, &Pose2::x); }},
    {C::kYDel, "y_del", "%.5f", [](const S& r) { return Part(r.delayed, &Pose2::y); }},
    {C::kYawDel, "yaw_del", "%.6f", [](const S& r) { return Part(r.delayed, &Pose2::yaw); }},
    {C::kXPred, "x_pred", "%.5f", [](const S& r) { return Part(r.predicted, &Pose2::x); }},
    {C::kYPred, "y_pred", "%.5f", [](const S& r) { return Part(r.predicted, &Pose2::y); }},
    {C::kYawPred, "yaw_pred", "%.6f", [](const S& r) { return Part(r.predicted, &Pose2::yaw); }},
    {C::kXRef, "x_ref", "%.5f", [](const S& r) { return Part(r.reference, &Pose2::x); }},
    {C::kYRef, "y_ref", "%.5f", [](const S& r) { return Part(r.reference, &Pose2::y); }},
    {C::kYawRef, "yaw_ref", "%.6f", [](const S& r) { return Part(r.reference, &Pose2::yaw); }},
    {C::kWindMps, "wind_mps", "%.3f", [](const S& r) -> Cell { return r.wind_across; }},
}};

constexpr bool InColumnOrder() {
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (static_cast<std::size_t>(kColumns[i].id) != i)
      return false;
  }
  return true;
}
static_assert(InColumnOrder(), "kColumns lists the columns in TimeseriesColumn's order");

void Append(std::string* out, const char* format, double value) {
  char text[64];
  const int n = std::snprintf(text, sizeof text, format, value);
  out->append(text, static_cast<std::size_t>(n));
}

}  // namespace

std::string_view ColumnName(TimeseriesColumn column) {
  return kColumns[static_cast<std::size_t>(column)].name;
}

std::string TimeseriesHeader() {
  std::string header;
  for (const Column& c : kColumns) {
    header += header.empty() ? "" : ",";
    header += c.name;
  }
  return header + "\n";
}

std::string FormatTimeseries(const std::vector<TimeseriesSample>& rows) {
  std::string out = TimeseriesHeader();
  out.reserve(out.size() + rows.size() * 200);
  for (const TimeseriesSample& row : rows) {
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      if (i > 0)
        out += ',';
      const Cell cell = kColumns[i].cell(row);
      if (const double* value = std::get_if<double>(&cell))
        Append(&out, kColumns[i].format, *value);
      else if (const std::string* const* text = std::get_if<const std::string*>(&cell))
        out += **text;
    }
    out += '\n';
  }
  return out;
}

std::string FormatNmpcLog(const std::vector<NmpcSolveRecord>& solves) {
  std::string out(kNmpcHeader);
  char head[224];
  char pair[48];
  for (const NmpcSolveRecord& s : solves) {
    std::snprintf(head, sizeof head, "%.3f,%s,%d,%s,%.4f,%.5f,%.5f,%.5f,%.5f,%.4f,", s.t,
                  control::ToString(s.status), s.iterations, control::ToString(s.fallback),
                  s.solve_ms, s.road_wheel_cmd, s.accel_cmd, s.yaw_rate_offset,
                  s.lateral_velocity_offset, s.lateral_capacity);
    out += head;
    for (std::size_t i = 0; i < s.path.size(); ++i) {
      std::snprintf(pair, sizeof pair, "%s%.3f:%.3f", i ? ";" : "", s.path[i].x, s.path[i].y);
      out += pair;
    }
    out += '\n';
  }
  return out;
}

std::string FormatHumanInput(const std::vector<HumanInputSample>& samples) {
  std::string out(kHumanInputHeader);
  char row[64];
  for (const HumanInputSample& h : samples) {
    std::snprintf(row, sizeof row, "%.3f,%.17g\n", h.t, h.steer);
    out += row;
  }
  return out;
}

}  // namespace teleopsim::app
