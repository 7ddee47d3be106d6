#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "app/sim/run_log.h"

namespace teleopsim::app {

// The CSV files of a run directory (docs/design.md section 8.4): their columns, once. The writers
// below, the readers (timeseries_reader, human_input) and the tests name columns through these.

// timeseries.csv, in file order.
enum class TimeseriesColumn {
  kT,
  kS,
  kRegion,
  kX,
  kY,
  kZ,
  kRoll,
  kPitch,
  kYaw,
  kV,
  kSteerWheelDeg,
  kRoadWheelDeg,
  kCte,
  kHeadingErr,
  kTau1,
  kTau2Transit,
  kTau2Age,
  kXDel,
  kYDel,
  kYawDel,
  kXPred,
  kYPred,
  kYawPred,
  kXRef,
  kYRef,
  kYawRef,
  kWindMps,
  kCount
};
std::string_view ColumnName(TimeseriesColumn column);

// The header line of each file, with its newline.
std::string TimeseriesHeader();
inline constexpr std::string_view kNmpcHeader =
    "t,status,iters,fallback,solve_ms,road_wheel_cmd,accel_cmd,yaw_rate_offset,"
    "lateral_velocity_offset,lateral_capacity,path\n";  // path: x:y pairs separated by ';'
inline constexpr std::string_view kHumanInputHeader = "t,steer\n";

// Each file's whole text: the header, then a row per record. Fixed precision per column, so a
// run's files are byte-identical whenever its results are.
std::string FormatTimeseries(const std::vector<TimeseriesSample>& rows);
std::string FormatNmpcLog(const std::vector<NmpcSolveRecord>& solves);
std::string FormatHumanInput(const std::vector<HumanInputSample>& samples);

}  // namespace teleopsim::app
