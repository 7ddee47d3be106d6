// Reading values: unknown keys, ranges, types and the --set syntax, each with the message that
// names where the value came from.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "app/config/config.h"
#include "tests/app/config/config_fixture.h"

namespace teleopsim::app {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;
using testing_config::ConfigTest;

TEST_F(ConfigTest, UnknownKeyInFileNamesFileKeyAndSuggestion) {
  const std::string message = FileError("[track]\nfiel = \"x.toml\"\n");
  EXPECT_THAT(message, HasSubstr(ScenarioPath() + ": line 2: unknown key 'track.fiel'"));
  EXPECT_THAT(message, HasSubstr("did you mean 'track.file'?"));
}

TEST_F(ConfigTest, UnknownKeyWithoutCloseMatchHasNoSuggestion) {
  const std::string message = FileError("completely_unrelated_name = 1\n");
  EXPECT_THAT(message, HasSubstr("unknown key 'completely_unrelated_name'"));
  EXPECT_THAT(message, Not(HasSubstr("did you mean")));
}

TEST_F(ConfigTest, UnknownKeyInUnknownTableIsReported) {
  EXPECT_THAT(FileError("[trak]\nfile = \"x\"\n"), HasSubstr("unknown key 'trak.file'"));
  EXPECT_THAT(FileError("[trak]\n"), HasSubstr("unknown key 'trak'"));
  EXPECT_THAT(FileError("\"track.file\" = \"x\"\n"), HasSubstr("unknown key"));
}

TEST_F(ConfigTest, UnknownKeyInSetNamesArgumentAndKey) {
  const std::string message = SetError({"track.fiel=x.toml"});
  EXPECT_THAT(message, HasSubstr("--set track.fiel=x.toml: unknown key 'track.fiel'"));
  EXPECT_THAT(message, HasSubstr("did you mean 'track.file'?"));
  EXPECT_THAT(SetError({"track=x"}), HasSubstr("'track' is a table of keys"));
}

TEST_F(ConfigTest, OutOfRangeInFileGivesRangeAndUnit) {
  EXPECT_THAT(FileError("[vehicle]\nmass = 50.0\n"),
              HasSubstr(ScenarioPath() +
                        ": line 2: key 'vehicle.mass' must be in [100, 10000] kg, got 50"));
  EXPECT_THAT(FileError("dt = 0.0\n"), HasSubstr("key 'dt' must be in (0, 1] s, got 0"));
  EXPECT_THAT(FileError("sim.threads = 65\n"), HasSubstr("must be in [1, 64], got 65"));
  EXPECT_THAT(FileError("steer_rate.speeds_kmh = [10, 400]\n"),
              HasSubstr("must have every element in [0, 300] km/h, got 400 at index 1"));
  EXPECT_THAT(FileError("controller.mode = \"lqr\"\n"),
              HasSubstr("key 'controller.mode' must be one of pid|mpc|manual, got \"lqr\""));
}

TEST_F(ConfigTest, OutOfRangeInSetGivesRange) {
  EXPECT_EQ(SetError({"steer_rate.ratio=-3"}),
            "--set steer_rate.ratio=-3: key 'steer_rate.ratio' must be in (0, 100], got -3");
  EXPECT_THAT(SetError({"steer_rate.ratio=0"}), HasSubstr("must be in (0, 100], got 0"));
  EXPECT_THAT(SetError({"controller.mode=PID"}), HasSubstr("must be one of pid|mpc|manual"));
  EXPECT_THAT(SetError({"steer_rate.speeds_kmh=1,2,-1"}),
              HasSubstr("every element in [0, 300] km/h, got -1 at index 2"));
}

TEST_F(ConfigTest, InclusiveBoundsAreAccepted) {
  const Config config = Config::Resolve(
      schema_, std::nullopt, {"steer_rate.ratio=100", "sim.threads=1", "dt=1", "vehicle.mass=100"});
  EXPECT_EQ(config.GetFloat("steer_rate.ratio"), 100.0);
  EXPECT_EQ(config.GetInt("sim.threads"), 1);
}

TEST_F(ConfigTest, WrongTypeInFileNamesExpectationAndActual) {
  EXPECT_THAT(FileError("[vehicle]\nmass = \"abc\"\n"),
              HasSubstr("key 'vehicle.mass' expects a number in [100, 10000] kg, got string "
                        "\"abc\""));
  EXPECT_THAT(FileError("sim.realtime = 1\n"),
              HasSubstr("key 'sim.realtime' expects a boolean (true or false), got integer 1"));
  EXPECT_THAT(FileError("sim.threads = 2.5\n"),
              HasSubstr("expects an integer in [1, 64], got float 2.5"));
  EXPECT_THAT(FileError("track.file = 3\n"), HasSubstr("expects a path string, got integer 3"));
  EXPECT_THAT(FileError("steer_rate.speeds_kmh = [1, \"x\"]\n"),
              HasSubstr("got array with string \"x\" at index 1"));
  EXPECT_THAT(FileError("steer_rate.speeds_kmh = 5\n"), HasSubstr("expects an array of numbers"));
  EXPECT_THAT(FileError("dt = inf\n"), HasSubstr("key 'dt' must be in (0, 1] s, got inf"));
}

TEST_F(ConfigTest, IntegralFloatIsAcceptedForIntKey) {
  EXPECT_EQ(ResolveFile("sim.threads = 8.0\n").GetInt("sim.threads"), 8);
  EXPECT_EQ(Config::Resolve(schema_, std::nullopt, {"sim.threads=1e1"}).GetInt("sim.threads"), 10);
}

TEST_F(ConfigTest, TableWhereValueExpectedAndViceVersa) {
  EXPECT_THAT(FileError("[track.file]\nname = \"x\"\n"),
              HasSubstr("key 'track.file' expects a path string, got table"));
  EXPECT_THAT(FileError("track = \"oval\"\n"),
              HasSubstr("'track' is a table of keys (e.g. 'track.file'), got string \"oval\""));
}

TEST_F(ConfigTest, WrongTypeInSet) {
  EXPECT_EQ(SetError({"vehicle.mass=abc"}),
            "--set vehicle.mass=abc: key 'vehicle.mass' expects a number in [100, 10000] kg, got "
            "\"abc\"");
  EXPECT_THAT(SetError({"vehicle.mass=1500kg"}), HasSubstr("expects a number"));
  EXPECT_THAT(SetError({"vehicle.mass=nan"}), HasSubstr("expects a number"));
  EXPECT_THAT(SetError({"vehicle.mass=inf"}), HasSubstr("expects a number"));
  EXPECT_THAT(SetError({"vehicle.mass="}), HasSubstr("expects a number"));
  EXPECT_THAT(SetError({"sim.threads=2.5"}), HasSubstr("expects an integer in [1, 64]"));
  EXPECT_THAT(SetError({"sim.threads=4x"}), HasSubstr("expects an integer"));
  EXPECT_THAT(SetError({"sim.realtime=maybe"}), HasSubstr("expects a boolean"));
  EXPECT_THAT(SetError({"steer_rate.speeds_kmh=1,,2"}), HasSubstr("expects an array of numbers"));
}

TEST_F(ConfigTest, BadSetSyntaxNamesTheArgument) {
  EXPECT_EQ(SetError({"sim.threads"}), "--set sim.threads: expected key=value");
  EXPECT_EQ(SetError({"=3"}), "--set =3: empty key, expected key=value");
  EXPECT_THAT(SetError({"sim.threads=2", " =3"}), HasSubstr("empty key"));
}

TEST_F(ConfigTest, BoolSpellings) {
  for (const char* spelling : {"true", "1", "yes", "on", "TRUE", "Yes", "On"}) {
    const Config config =
        Config::Resolve(schema_, std::nullopt, {std::string("sim.realtime=") + spelling});
    EXPECT_TRUE(config.GetBool("sim.realtime")) << spelling;
  }
  for (const char* spelling : {"false", "0", "no", "off", "False", "NO", "OFF"}) {
    const Config config = Config::Resolve(
        schema_, std::nullopt, {"sim.realtime=true", std::string("sim.realtime=") + spelling});
    EXPECT_FALSE(config.GetBool("sim.realtime")) << spelling;
  }
}

TEST_F(ConfigTest, ListParsingInSet) {
  auto list = [&](const std::string& text) {
    return Config::Resolve(schema_, std::nullopt, {"steer_rate.speeds_kmh=" + text})
        .GetFloatList("steer_rate.speeds_kmh");
  };
  EXPECT_THAT(list("14,16,18"), ElementsAre(14.0, 16.0, 18.0));
  EXPECT_THAT(list("[14, 16.5, 18]"), ElementsAre(14.0, 16.5, 18.0));
  EXPECT_THAT(list("+1, 2e1"), ElementsAre(1.0, 20.0));
  EXPECT_THAT(list("7"), ElementsAre(7.0));
  EXPECT_TRUE(list("").empty());
  EXPECT_TRUE(list("[]").empty());
  EXPECT_THAT(SetError({"steer_rate.speeds_kmh=[1,2"}), HasSubstr("expects an array of numbers"));
  EXPECT_THAT(SetError({"steer_rate.speeds_kmh=1,2,"}), HasSubstr("expects an array of numbers"));
}

TEST_F(ConfigTest, TomlSyntaxErrorNamesFileLineAndColumn) {
  const std::string message = FileError("dt = 0.01\n[sim]\nthreads = = 3\n");
  EXPECT_THAT(message, HasSubstr(ScenarioPath() + ": line 3, column "));
  EXPECT_THAT(message, HasSubstr("TOML syntax error"));
}

TEST_F(ConfigTest, MissingFileIsAConfigError) {
  try {
    Config::Resolve(schema_, dir_ / "missing.toml", {});
    FAIL() << "no error for a missing file";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr("missing.toml: cannot open config file: No such file or directory"));
  }
}

}  // namespace
}  // namespace teleopsim::app
