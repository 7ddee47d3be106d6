#include "app/io/run_csv.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "app/io/timeseries_reader.h"

namespace teleopsim::app {
namespace {

// the cells of each line
std::vector<std::vector<std::string>> Lines(const std::string& csv) {
  std::vector<std::vector<std::string>> lines;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string>& cells = lines.emplace_back();
    std::stringstream cs(line);
    for (std::string cell; std::getline(cs, cell, ',');)
      cells.push_back(cell);
    if (!line.empty() && line.back() == ',')
      cells.emplace_back();
  }
  return lines;
}

TimeseriesSample Sample() {
  // a delay mode without the Smith predictor: a delayed pose, no predicted or reference one
  return {.t = 1.23,
          .s = 12.5,
          .region = "C",
          .x = 1.0,
          .y = -2.0,
          .z = 0.0,
          .roll = 0.0,
          .pitch = 0.0,
          .yaw = 0.5,
          .v = 7.0,
          .steer_wheel = 0.1,
          .road_wheel = 0.1 / 16.0,
          .cte = -0.25,
          .heading_err = 0.0,
          .tau1 = 0.06,
          .tau2_transit = 0.2,
          .tau2_age = 0.21,
          .delayed = control::Pose2{0.5, -1.5, 0.45},
          .predicted = std::nullopt,
          .reference = std::nullopt,
          .wind_across = 3.5};
}

TEST(RunCsv, TheHeaderIsTheDocumentedColumnListInEnumOrder) {
  EXPECT_EQ(TimeseriesHeader(),
            "t,s,region,x,y,z,roll,pitch,yaw,v,steer_wheel_deg,road_wheel_deg,cte,heading_err,"
            "tau1,tau2_transit,tau2_age,x_del,y_del,yaw_del,x_pred,y_pred,yaw_pred,x_ref,y_ref,"
            "yaw_ref,wind_mps\n");
  EXPECT_EQ(ColumnName(TimeseriesColumn::kT), "t");
  EXPECT_EQ(ColumnName(TimeseriesColumn::kTau2Age), "tau2_age");
  EXPECT_EQ(ColumnName(TimeseriesColumn::kWindMps), "wind_mps");
}

TEST(RunCsv, EveryRowHasEveryColumnAndAPoseTheModeLacksIsEmpty) {
  const auto lines = Lines(FormatTimeseries({Sample()}));
  ASSERT_EQ(lines.size(), 2u);
  const auto& header = lines[0];
  const auto& row = lines[1];
  ASSERT_EQ(row.size(), header.size());
  auto cell = [&](TimeseriesColumn c) { return row[static_cast<std::size_t>(c)]; };
  EXPECT_EQ(cell(TimeseriesColumn::kT), "1.230");
  EXPECT_EQ(cell(TimeseriesColumn::kRegion), "C");
  EXPECT_EQ(cell(TimeseriesColumn::kSteerWheelDeg), "5.7296");  // degrees, as the name says
  EXPECT_EQ(cell(TimeseriesColumn::kTau1), "0.0600");
  EXPECT_EQ(cell(TimeseriesColumn::kXDel), "0.50000");
  EXPECT_EQ(cell(TimeseriesColumn::kYawDel), "0.450000");
  EXPECT_EQ(cell(TimeseriesColumn::kXPred), "");  // no Smith predictor in this sample
  EXPECT_EQ(cell(TimeseriesColumn::kYawRef), "");
  EXPECT_EQ(cell(TimeseriesColumn::kWindMps), "3.500");
}

TEST(RunCsv, TheReaderReadsBackWhatTheWriterWrote) {
  TimeseriesSample later = Sample();
  later.t = 1.24;
  const std::vector<TimeseriesRow> rows =
      ParseTimeseries(FormatTimeseries({Sample(), later}), "timeseries.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].t, 1.23);
  EXPECT_EQ(rows[0].region, "C");
  EXPECT_NEAR(rows[0].steer_wheel, 0.1, 1e-5);
  EXPECT_NEAR(rows[0].tau2, 0.21, 1e-9);  // the frame's age
  ASSERT_TRUE(rows[0].delayed.has_value());
  EXPECT_NEAR(rows[0].delayed->y, -1.5, 1e-9);
  EXPECT_FALSE(rows[0].predicted.has_value());
  EXPECT_FALSE(rows[0].reference.has_value());
}

TEST(RunCsv, NmpcAndHumanInputRows) {
  NmpcSolveRecord solve;
  solve.t = 0.02;
  solve.status = control::NmpcStatus::kCapped;
  solve.iterations = 12;
  solve.fallback = control::NmpcFallback::kShiftedPlan;
  solve.solve_ms = 1.5;
  solve.lateral_capacity = 9.5;
  solve.path = {{1.0, 2.0, 0.0}, {1.5, 2.25, 0.0}};
  EXPECT_EQ(FormatNmpcLog({solve}), std::string(kNmpcHeader) +
                                        "0.020,capped,12,shifted_plan,1.5000,0.00000,0.00000,"
                                        "0.00000,0.00000,9.5000,1.000:2.000;1.500:2.250\n");
  EXPECT_EQ(FormatHumanInput({{.t = 0.5, .steer = -0.25}}),
            std::string(kHumanInputHeader) + "0.500,-0.25\n");
}

}  // namespace
}  // namespace teleopsim::app
