// The human modes without a display: a scripted person drives human-srpt and human-direct, the
// run logs every steering value, and the recorded input replays the run bit for bit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/human_input.h"
#include "app/io/run_csv.h"
#include "app/io/timeseries_reader.h"
#include "app/sim/closed_loop.h"
#include "tests/app/run_cli.h"

namespace teleopsim::app {
namespace {

using testing_cli::FreshDir;
using testing_cli::RunTeleopsim;
using testing_cli::Slurp;

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

struct Fixture {
  Config config = ResolveWithVehicle(BuildSchema(), std::nullopt, {});
  physics::VehicleParams vehicle = VehicleParamsFrom(config);
  physics::Track track = physics::Track::Load(kData / "short.toml");

  RunSettings Settings(const std::string& mode) const {
    RunSettings s = RunSettingsFrom(config);
    s.mode = *FindMode(mode);
    s.speed_kmh = 18.0;
    s.seed = 4;
    return s;
  }
};

// A person who watches the car: in human-srpt they nudge the look-ahead outline toward the
// centreline, in human-direct they steer against the car's cross-track and heading errors.
HumanSteer Attentive(const physics::Track& track, const ClosedLoopRun* const* run) {
  return [&track, run, u = 0.0](double) mutable {
    const FrameSample f = (*run)->Sample();
    const control::Pose2 seen = f.reference.value_or(f.X_WV);
    const physics::TrackProjection p = track.Project(Eigen::Vector2d(seen.x, seen.y), seen.yaw);
    if (f.reference)
      u = std::clamp(u - 0.02 * p.lateral_m - 0.05 * p.heading_error, -1.0, 1.0);
    else
      u = std::clamp(-0.15 * p.lateral_m - 0.8 * p.heading_error, -1.0, 1.0);
    return u;
  };
}

TEST(HumanModes, AScriptedPersonDrivesEveryHumanModeAndTheInputIsLogged) {
  const Fixture f;
  for (const char* mode : {"human-srpt", "human-direct", "human-smith"}) {
    const ClosedLoopRun* view = nullptr;
    ClosedLoopRun run(f.track, f.vehicle, f.Settings(mode), false, {}, Attentive(f.track, &view));
    view = &run;
    while (run.Step()) {
    }
    const RunResult r = run.Finish();
    EXPECT_TRUE(r.finished) << mode;
    EXPECT_EQ(r.resets, 0) << mode;
    // the scripted person is deterministic: within 10 % of the measured max (human-srpt 0.322 m,
    // human-direct and human-smith 1.289 m)
    const double measured_max_m = std::string(mode) == "human-srpt" ? 0.322 : 1.289;
    EXPECT_NEAR(r.lap.max_cte_m, measured_max_m, 0.1 * measured_max_m) << mode;
    // one row per 30 Hz operator tick
    const RecordedHumanInput input =
        RecordedHumanInput::Parse(FormatHumanInput(r.human_input), mode);
    EXPECT_NEAR(static_cast<double>(input.size()), 30.0 * r.timing.sim_s, 2.0) << mode;
    EXPECT_EQ(r.nmpc_solves.empty(), std::string(mode) != "human-srpt") << mode;
    // human-smith shows the person the Smith-predicted pose too, and logs it
    const std::vector<TimeseriesRow> rows = ParseTimeseries(FormatTimeseries(r.timeseries), mode);
    ASSERT_FALSE(rows.empty());
    EXPECT_EQ(rows.back().predicted.has_value(), std::string(mode) == "human-smith") << mode;
  }
}

TEST(HumanModes, TheRecordedInputReplaysTheRunExactly) {
  const Fixture f;
  const ClosedLoopRun* view = nullptr;
  ClosedLoopRun live(f.track, f.vehicle, f.Settings("human-srpt"), false, {},
                     Attentive(f.track, &view));
  view = &live;
  while (live.Step()) {
  }
  const RunResult a = live.Finish();
  const RecordedHumanInput input =
      RecordedHumanInput::Parse(FormatHumanInput(a.human_input), "live");
  const RunResult b =
      RunClosedLoop(f.track, f.vehicle, f.Settings("human-srpt"), false, {}, input.AsSteer());
  EXPECT_EQ(FormatTimeseries(a.timeseries), FormatTimeseries(b.timeseries));
  EXPECT_EQ(FormatHumanInput(a.human_input), FormatHumanInput(b.human_input));
}

TEST(HumanModes, AHumanModeWithoutAPersonIsAnError) {
  const Fixture f;
  EXPECT_THROW(RunClosedLoop(f.track, f.vehicle, f.Settings("human-direct"), false),
               std::invalid_argument);
}

TEST(HumanInput, HoldsTheLatestValueAndRejectsBadRows) {
  const RecordedHumanInput input =
      RecordedHumanInput::Parse("t,steer\n0.000,0.25\n0.033,-1\n0.067,0.5\n", "in.csv");
  EXPECT_EQ(input.At(-1.0), 0.0);
  EXPECT_EQ(input.At(0.0), 0.25);
  EXPECT_EQ(input.At(0.0333333), -1.0);
  EXPECT_EQ(input.At(0.05), -1.0);
  EXPECT_EQ(input.At(9.0), 0.5);
  struct Case {
    const char* text;
    const char* expected;
  };
  for (const Case& c : {Case{"t,steer\n0.0,1.5\n", "in.csv:2:5: column 'steer': 1.5 is outside"},
                        Case{"t,steer\n0.1,0\n0.0,0\n", "in.csv:3:1: column 't': times go back"},
                        Case{"t,steer\n0.1,left\n", "'left' is not a number"},
                        Case{"time,steer\n", "the header has no column 't'"}}) {
    try {
      RecordedHumanInput::Parse(c.text, "in.csv");
      ADD_FAILURE() << c.text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(HumanModes, RunCommandReplaysAHumanInputFile) {
  const std::filesystem::path in = FreshDir("human_in") / "human_input.csv";
  std::filesystem::create_directories(in.parent_path());
  {
    std::ofstream file(in);
    file << "t,steer\n0.000,0\n2.000,0.4\n3.000,-0.4\n4.000,0\n";
  }
  const std::string args = "run --mode human-srpt --speed 15 --track " +
                           (kData / "short.toml").string() + " --human-input " + in.string();
  const std::filesystem::path out = FreshDir("human_run");
  const auto r = RunTeleopsim(args + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string logged = Slurp(out / "human_input.csv");
  EXPECT_EQ(logged.rfind("t,steer\n", 0), 0u);
  // the logged input replays the same run
  const std::filesystem::path again = FreshDir("human_run_again");
  const auto r2 =
      RunTeleopsim("run --config " + (out / "config.resolved.toml").string() + " --human-input " +
                   (out / "human_input.csv").string() + " --out " + again.string());
  ASSERT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_EQ(Slurp(out / "timeseries.csv"), Slurp(again / "timeseries.csv"));
  EXPECT_EQ(logged, Slurp(again / "human_input.csv"));

  const std::filesystem::path none = FreshDir("human_none");
  const auto missing = RunTeleopsim("run --mode human-direct --out " + none.string());
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.output.find("driven by a person"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(none));
  const auto wrong = RunTeleopsim("run --mode delay-srpt --human-input " + in.string() + " --out " +
                                  none.string());
  EXPECT_EQ(wrong.exit_code, 1);
  EXPECT_NE(wrong.output.find("no person in the loop"), std::string::npos) << wrong.output;
}

}  // namespace
}  // namespace teleopsim::app
