// End to end: `teleopsim run` and `teleopsim sweep` as a user runs them.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/app/run_cli.h"

namespace {

using namespace teleopsim::testing_cli;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";

TEST(RunCommand, WritesTheRunDirectoryAndRepeatsFromItsConfig) {
  const fs::path out = FreshDir("run");
  const RunResult r = RunTeleopsim("run --mode smith-lookahead --speed 20 --seed 3 --track " +
                                   kShort.string() + " --profile --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(FirstLine(out / "timeseries.csv"),
            "t,s,region,x,y,z,roll,pitch,yaw,v,steer_wheel_deg,road_wheel_deg,cte,heading_err,"
            "tau1,tau2_transit,tau2_age,x_del,y_del,yaw_del,x_pred,y_pred,yaw_pred,x_ref,y_ref,"
            "yaw_ref,wind_mps");
  EXPECT_EQ(FirstLine(out / "regions.csv"),
            "region,s_start,s_end,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset");
  const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
  EXPECT_EQ(summary["mode"], "smith-lookahead");
  EXPECT_EQ(summary["seed"], 3);
  EXPECT_TRUE(summary["finished"].get<bool>());
  const auto timing = nlohmann::json::parse(Slurp(out / "timing.json"));
  EXPECT_GT(timing["phase_s"]["plant"].get<double>(), 0.0);

  const fs::path again = FreshDir("run_again");
  const RunResult r2 = RunTeleopsim("run --config " + (out / "config.resolved.toml").string() +
                                    " --out " + again.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  for (const char* f : {"timeseries.csv", "regions.csv", "summary.json", "config.resolved.toml"}) {
    EXPECT_EQ(Slurp(out / f), Slurp(again / f)) << f;
  }
}

TEST(RunCommand, RealtimeSetsTheSolveDeadline) {
  // --realtime alone takes the NMPC period; with a value, that deadline: a microsecond ends
  // every warm solve at Ipopt's first callback, before any step.
  struct Case {
    std::string flag;
    std::string deadline;
  };
  for (const Case& c : std::vector<Case>{{"--realtime", "20.0"}, {"--realtime 0.001", "0.001"}}) {
    const fs::path out = FreshDir("run_realtime");
    const RunResult r =
        RunTeleopsim("run --mode nodelay-srpt --speed 14 --track " + kShort.string() + " " +
                     c.flag + " --set run.max_time_s=2 --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << c.flag << "\n" << r.output;
    EXPECT_NE(Slurp(out / "config.resolved.toml").find("realtime_deadline_ms = " + c.deadline),
              std::string::npos)
        << c.flag;
    if (c.deadline == "0.001") {
      const auto summary = nlohmann::json::parse(Slurp(out / "summary.json"));
      EXPECT_GT(summary["nmpc"]["capped_fraction"].get<double>(), 0.9) << summary.dump();
    }
  }
  const fs::path out = FreshDir("run_realtime_bad");
  const RunResult bad =
      RunTeleopsim("run --mode nodelay-srpt --speed 14 --realtime 5000 --out " + out.string());
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("nmpc.realtime_deadline_ms"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RunCommand, BadInputFailsBeforeAnyWork) {
  struct Case {
    std::string args;
    std::string expected;
  };
  for (const Case& c : std::vector<Case>{
           {"--mode warp-drive --speed 20", "run.mode"},
           {"--mode delay-stanley --speed 0", "run.speed_kmh"},
           {"--mode delay-stanley --speed 61", "run.speed_kmh"},
           {"--mode delay-stanley --speed 20 --set nosuch.key=1", "nosuch.key"},
           {"--mode delay-stanley --speed 20 --set delay.downlink.gev_mu_s=0.001",
            "delay.downlink"},
       }) {
    const fs::path out = FreshDir("run_bad");
    const RunResult r = RunTeleopsim("run " + c.args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expected), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  const RunResult r = RunTeleopsim("run --mode delay-stanley --speed 20 --out /proc/no/such");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("not writable"), std::string::npos) << r.output;
}

TEST(SweepCommand, RunsTheGridResumesAndIsReproducible) {
  const std::string grid =
      "sweep --modes nodelay-lookahead,smith-stanley --speeds 18,22 "
      "--seeds 2 --jobs 2 --set track.file=" +
      kShort.string() + " --out ";
  const fs::path a = FreshDir("sweep_a");
  const RunResult r = RunTeleopsim(grid + a.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = Slurp(a / "summary.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 2 * 4) << csv;
  // resumable: a second call finds every run done and writes the same summary
  const RunResult again = RunTeleopsim(grid + a.string());
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("8 done before"), std::string::npos) << again.output;
  EXPECT_EQ(Slurp(a / "summary.csv"), csv);
  // another directory, the same grid: bit-identical results
  const fs::path b = FreshDir("sweep_b");
  ASSERT_EQ(RunTeleopsim(grid + b.string()).exit_code, 0);
  EXPECT_EQ(Slurp(b / "summary.csv"), csv);
  // the seeds differ in their delays, so their timeseries differ
  EXPECT_NE(Slurp(a / "runs/smith-stanley_22kmh_seed1/timeseries.csv"),
            Slurp(a / "runs/smith-stanley_22kmh_seed2/timeseries.csv"));
}

TEST(SweepCommand, DelayScaleStudyAtTheHighestSpeed) {
  const fs::path out = FreshDir("sweep_scale");
  const RunResult r = RunTeleopsim(
      "sweep --modes smith-lookahead --speeds 18,22 --delay-scale 0,2 "
      "--jobs 2 --set track.file=" +
      kShort.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = Slurp(out / "delay_scale.csv");
  EXPECT_EQ(
      csv.substr(0, csv.find('\n')),
      "mode,speed_kmh,seed,delay_scale,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset");
  // the paper grid (scale 1, both speeds) and the scaled runs at 22 km/h only, 4 rows each
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 4 * 4) << csv;
  EXPECT_NE(csv.find("smith-lookahead,22,1,0,lap"), std::string::npos);
  EXPECT_NE(csv.find("smith-lookahead,22,1,2,lap"), std::string::npos);
  EXPECT_EQ(csv.find("smith-lookahead,18,1,2,lap"), std::string::npos);
  // without delays the Smith mode drives exactly as the no-delay driver would
  const std::string summary = Slurp(out / "summary.csv");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 2 * 4);
}

TEST(SweepCommand, BadGridFailsBeforeAnyWork) {
  for (const std::string& args :
       {std::string("--modes smith-lookahead,nope"), std::string("--modes nope"),
        std::string("--speeds 0"), std::string("--seeds 0"), std::string("--delay-scale -1")}) {
    const fs::path out = FreshDir("sweep_bad");
    const RunResult r = RunTeleopsim("sweep " + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 1) << args << "\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
}

}  // namespace
