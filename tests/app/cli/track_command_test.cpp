// End to end: the `teleopsim track` and `teleopsim config` commands as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/app/run_cli.h"

namespace {

using namespace teleopsim::testing_cli;

TEST(TrackCommand, AnExplicitSetWinsOverTheTrackFlag) {
  // command flags go before the user's --set (config_options.h), for --track as for every flag
  const fs::path out = FreshDir("set_wins");
  const fs::path figure8 = kAssets / "tracks/figure8.toml";
  const RunResult r =
      RunTeleopsim("track --track " + (kAssets / "tracks/paper.toml").string() +
                   " --set track.file=" + figure8.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(Slurp(out / "config.resolved.toml").find(figure8.string()), std::string::npos);
  EXPECT_NE(r.output.find("track 'figure8'"), std::string::npos) << r.output;
  // not the paper track's 438 m
  EXPECT_GT(
      std::abs(nlohmann::json::parse(Slurp(out / "track.json"))["length_m"].get<double>() - 438.0),
      10.0);
}

TEST(TrackCommand, WritesTheReportAndARerunnableConfig) {
  const fs::path out = FreshDir("report");
  const RunResult r = RunTeleopsim("track --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f :
       {"centerline.csv", "regions.csv", "steer_rate.csv", "track.json", "config.resolved.toml"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  std::istringstream centerline(Slurp(out / "centerline.csv"));
  std::string line;
  std::getline(centerline, line);
  EXPECT_EQ(line, "s,x,y,heading,curvature,region,mu");
  double prev_s = -1.0;
  int rows = 0;
  while (std::getline(centerline, line)) {
    const double s = std::stod(line);
    if (prev_s >= 0.0) {
      EXPECT_LE(s - prev_s, 0.1 + 1e-4);
    }
    prev_s = s;
    ++rows;
  }
  EXPECT_GE(rows, 4380);
  EXPECT_EQ(FirstLine(out / "steer_rate.csv"), "s,region,speed_kmh,steer_rate_dps");
  EXPECT_EQ(FirstLine(out / "regions.csv"), "region,s_start,s_end");

  const auto json = nlohmann::json::parse(Slurp(out / "track.json"));
  EXPECT_NEAR(json["length_m"].get<double>(), 438.0, 0.5);
  ASSERT_EQ(json["regions"].size(), 8u);
  for (const auto& region : json["regions"]) {
    const std::string name = region["name"];
    for (const auto& v : region["max_steer_rate"]) {
      const double kmh = v["speed_kmh"];
      const bool expect_over = (name == "C" || name == "H") && kmh >= 24.0;
      EXPECT_EQ(v["over_limit"].get<bool>(), expect_over) << name << " at " << kmh;
    }
  }

  // the resolved configuration repeats the run exactly
  const fs::path again = FreshDir("again");
  const RunResult r2 = RunTeleopsim("track --config " + (out / "config.resolved.toml").string() +
                                    " --out " + again.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  for (const char* f : {"centerline.csv", "steer_rate.csv", "track.json", "config.resolved.toml"}) {
    EXPECT_EQ(Slurp(out / f), Slurp(again / f)) << f;
  }
}

TEST(TrackCommand, OverridesReachTheReport) {
  const fs::path out = FreshDir("override");
  const RunResult r = RunTeleopsim(
      "track --set steer_rate.speeds_kmh=10,30 --set vehicle.steering.rate_limit_dps=500 "
      "--track " +
      (kAssets / "tracks/figure8.toml").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(Slurp(out / "track.json"));
  EXPECT_EQ(json["name"], "figure8");
  EXPECT_EQ(json["speeds_kmh"], nlohmann::json::array({10.0, 30.0}));
  EXPECT_DOUBLE_EQ(json["steer_rate_limit_dps"].get<double>(), 500.0);
}

TEST(TrackCommand, BadInputFailsBeforeWritingAnything) {
  struct Case {
    std::string args;
    std::string expected;
  };
  const fs::path bad_track = teleopsim::testing_files::ScratchDir() / "bad_track.toml";
  std::ofstream(bad_track) << "name = \"x\"\nwidth_m = -1.0\nregions = [\"A\"]\n";
  for (const Case& c : std::vector<Case>{
           {"--set vehicle.steering.ratio=-3", "vehicle.steering.ratio"},
           {"--set steer_rate.speeds_kmh=abc", "steer_rate.speeds_kmh"},
           {"--set track.nosuchkey=1", "track.nosuchkey"},
           {"--set track.sample_spacing_m=0.5", "track.sample_spacing_m"},
           {"--track " + bad_track.string(), bad_track.string() + ": key 'width_m'"},
           {"--track /nonexistent.toml", "/nonexistent.toml"},
       }) {
    const fs::path out = FreshDir("bad");
    const RunResult r = RunTeleopsim("track " + c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args << ": wrote output despite the error";
  }
  EXPECT_EQ(RunTeleopsim("track").exit_code, 2) << "--out is required";
  EXPECT_NE(RunTeleopsim("nosuchcommand").exit_code, 0);
}

TEST(ConfigCommand, EveryShippedScenarioResolves) {
  int scenarios = 0;
  for (const auto& entry : fs::directory_iterator(kAssets / "scenarios")) {
    const RunResult r = RunTeleopsim("config --config " + entry.path().string());
    EXPECT_EQ(r.exit_code, 0) << entry.path() << "\n" << r.output;
    ++scenarios;
  }
  EXPECT_GE(scenarios, 2);
  const fs::path out = FreshDir("scenario");
  const RunResult r = RunTeleopsim(
      "track --config " + (kAssets / "scenarios/figure8.toml").string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(nlohmann::json::parse(Slurp(out / "track.json"))["name"], "figure8");
}

TEST(ConfigCommand, ListsEveryKeyWithUnitAndRange) {
  const RunResult r = RunTeleopsim("config --list");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* key :
       {"track.file", "track.sample_spacing_m", "steer_rate.speeds_kmh", "vehicle.file",
        "vehicle.mass_kg", "vehicle.steering.ratio", "plant.dt_s", "maneuver.mu_list"}) {
    EXPECT_NE(r.output.find(key), std::string::npos) << key;
  }
  EXPECT_NE(r.output.find("deg/s"), std::string::npos);
  const RunResult resolved = RunTeleopsim("config --set vehicle.steering.ratio=15");
  ASSERT_EQ(resolved.exit_code, 0) << resolved.output;
  EXPECT_NE(resolved.output.find("ratio = 15.0"), std::string::npos) << resolved.output;
}

}  // namespace
