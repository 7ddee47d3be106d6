// End to end: `teleopsim maneuver` writes its run directory, and bad input fails cleanly.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/run_cli.h"

namespace {

using namespace teleopsim::testing_cli;

TEST(ManeuverCommand, WritesTimeseriesSummaryAndConfig) {
  const fs::path out = FreshDir("maneuver");
  const RunResult r = RunTeleopsim("maneuver static --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(FirstLine(out / "timeseries.csv")
                .rfind("t,x,y,z,roll,pitch,yaw,vx,vy,yaw_rate,ax,ay,steer_wheel_deg,road_wheel_deg,"
                       "fz_fl,fz_fr,fz_rl,fz_rr",
                       0),
            0u);
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["maneuver"], "static");
  EXPECT_EQ(summary["vehicle"], "sedan");
  EXPECT_TRUE(fs::exists(out / "config.resolved.toml"));
}

TEST(ManeuverCommand, SecondVehicleAndOverrides) {
  const fs::path out = FreshDir("maneuver_compact");
  const RunResult r = RunTeleopsim(
      "maneuver actuator-step --vehicle " + (kAssets / "vehicles/compact.toml").string() +
      " --set vehicle.steering.rate_limit_dps=720 --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["vehicle"], "compact");
  EXPECT_NEAR(summary["result"]["rate_dps"].get<double>(), 720.0, 0.72);
}

TEST(ManeuverCommand, BadInputFailsBeforeWritingAnything) {
  for (const std::string& args :
       {std::string("static --set vehicle.mass_kg=-5"), std::string("static --set plant.dt_s=0.01"),
        std::string("static --vehicle /nonexistent.toml")}) {
    const fs::path out = FreshDir("maneuver_bad");
    const RunResult r = RunTeleopsim("maneuver " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  EXPECT_EQ(RunTeleopsim("maneuver barrel-roll --out /tmp/x").exit_code, 2);
}

}  // namespace
