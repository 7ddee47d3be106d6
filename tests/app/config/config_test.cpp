#include "app/config/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/config/config_schema.h"
#include "app/io/run_output.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr char kDefaultTrack[] = "/opt/teleopsim/tracks/oval.toml";

ConfigSchema TestSchema() {
  ConfigSchema schema;
  schema.Add({.name = "dt",
              .type = ConfigType::kFloat,
              .default_value = 0.01,
              .unit = "s",
              .min = 0.0,
              .max = 1.0,
              .min_exclusive = true,
              .help = "Physics time step"});
  schema.Add({.name = "sim.realtime",
              .type = ConfigType::kBool,
              .default_value = false,
              .help = "Pace the simulation to the wall clock"});
  schema.Add({.name = "sim.threads",
              .type = ConfigType::kInt,
              .default_value = std::int64_t{4},
              .min = 1,
              .max = 64,
              .help = "Worker threads"});
  schema.Add({.name = "steer_rate.ratio",
              .type = ConfigType::kFloat,
              .default_value = 16.0,
              .min = 0.0,
              .max = 100.0,
              .min_exclusive = true,
              .help = "Steering ratio"});
  schema.Add({.name = "steer_rate.speeds_kmh",
              .type = ConfigType::kFloatList,
              .default_value = std::vector<double>{0.0, 50.0, 100.0},
              .unit = "km/h",
              .min = 0.0,
              .max = 300.0,
              .help = "Speeds of the steer-rate table"});
  schema.Add({.name = "track.file",
              .type = ConfigType::kPath,
              .default_value = std::string(kDefaultTrack),
              .help = "Track description"});
  schema.Add({.name = "vehicle.mass",
              .type = ConfigType::kFloat,
              .default_value = 1500.0,
              .unit = "kg",
              .min = 100.0,
              .max = 10000.0,
              .help = "Curb mass"});
  schema.Add({.name = "controller.mode",
              .type = ConfigType::kEnum,
              .default_value = std::string("pid"),
              .choices = {"pid", "mpc", "manual"},
              .help = "Lateral controller"});
  schema.Add({.name = "run.label",
              .type = ConfigType::kString,
              .default_value = std::string("baseline"),
              .help = "Free-form run label"});
  return schema;
}

class ConfigTest : public testing_files::TempDirTest {
 protected:
  Config ResolveFile(const std::string& content, const std::vector<std::string>& sets = {}) {
    return Config::Resolve(schema_, WriteFile("scenario.toml", content), sets);
  }

  // The ConfigError message of resolving `content` (and `sets`); fails the test if none.
  std::string FileError(const std::string& content, const std::vector<std::string>& sets = {}) {
    SCOPED_TRACE("scenario file:\n" + content);
    return LayerError({{WriteFile("scenario.toml", content), ""}}, sets);
  }

  std::string SetError(const std::vector<std::string>& sets) {
    try {
      Config::Resolve(schema_, std::nullopt, sets);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError for --set " << sets.front();
    return "";
  }

  // The ConfigError message of resolving `layers` and `sets`; fails the test if none.
  std::string LayerError(const std::vector<ConfigLayer>& layers,
                         const std::vector<std::string>& sets = {}) {
    try {
      Config::Resolve(schema_, layers, sets);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no ConfigError";
    return "";
  }

  std::string ScenarioPath() const { return (dir_ / "scenario.toml").string(); }

  ConfigSchema schema_ = TestSchema();
};

TEST_F(ConfigTest, DefaultsWithoutFileOrSets) {
  const Config config = Config::Resolve(schema_, std::nullopt, {});
  EXPECT_EQ(config.GetFloat("dt"), 0.01);
  EXPECT_FALSE(config.GetBool("sim.realtime"));
  EXPECT_EQ(config.GetInt("sim.threads"), 4);
  EXPECT_EQ(config.GetFloat("steer_rate.ratio"), 16.0);
  EXPECT_THAT(config.GetFloatList("steer_rate.speeds_kmh"), ElementsAre(0.0, 50.0, 100.0));
  EXPECT_EQ(config.GetPath("track.file"), fs::path(kDefaultTrack));
  EXPECT_EQ(config.GetString("controller.mode"), "pid");
  EXPECT_EQ(config.GetString("run.label"), "baseline");
}

TEST_F(ConfigTest, FileOverridesDefaultsWithNestedTables) {
  const Config config = ResolveFile(R"(
dt = 0.005
[sim]
realtime = true
threads = 8
[steer_rate]
ratio = 14.5
speeds_kmh = [10, 20.5, 30]
[controller]
mode = "mpc"
)");
  EXPECT_EQ(config.GetFloat("dt"), 0.005);
  EXPECT_TRUE(config.GetBool("sim.realtime"));
  EXPECT_EQ(config.GetInt("sim.threads"), 8);
  EXPECT_EQ(config.GetFloat("steer_rate.ratio"), 14.5);
  EXPECT_THAT(config.GetFloatList("steer_rate.speeds_kmh"), ElementsAre(10.0, 20.5, 30.0));
  EXPECT_EQ(config.GetString("controller.mode"), "mpc");
  EXPECT_EQ(config.GetFloat("vehicle.mass"), 1500.0);  // untouched keys keep their default
}

TEST_F(ConfigTest, DottedKeysAndMixedFormsMapToTheSameNames) {
  const Config dotted = ResolveFile(R"(
sim.threads = 2
steer_rate.ratio = 12.0
vehicle.mass = 900
)");
  const Config nested = ResolveFile(R"(
[sim]
threads = 2
[steer_rate]
ratio = 12.0
[vehicle]
mass = 900
)");
  const Config mixed = ResolveFile(R"(
sim.threads = 2
[steer_rate]
ratio = 12.0
[vehicle]
mass = 900
)");
  EXPECT_EQ(dotted.GetInt("sim.threads"), 2);
  EXPECT_EQ(dotted.GetFloat("vehicle.mass"), 900.0);  // integer accepted for a float key
  EXPECT_TRUE(dotted == nested);
  EXPECT_TRUE(dotted == mixed);
}

TEST_F(ConfigTest, SetOverridesAreAppliedAfterTheFileInOrder) {
  const Config config = ResolveFile(
      "[sim]\nthreads = 8\n[vehicle]\nmass = 900.0\n",
      {"sim.threads=16", "run.label=a=b", "sim.threads = 32", "controller.mode=manual"});
  EXPECT_EQ(config.GetInt("sim.threads"), 32);  // the last --set wins
  EXPECT_EQ(config.GetFloat("vehicle.mass"), 900.0);
  EXPECT_EQ(config.GetString("run.label"), "a=b");  // only the first '=' separates
  EXPECT_EQ(config.GetString("controller.mode"), "manual");
}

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

TEST_F(ConfigTest, RelativePathInFileResolvesAgainstFileDirectory) {
  const fs::path file =
      WriteFile("scenarios/city/run.toml", "track.file = \"../tracks/./ring.toml\"\n");
  const Config config = Config::Resolve(schema_, file, {});
  EXPECT_EQ(config.GetPath("track.file"), (dir_ / "scenarios/tracks/ring.toml").lexically_normal());
  EXPECT_TRUE(config.GetPath("track.file").is_absolute());
}

TEST_F(ConfigTest, AbsolutePathInFileIsKeptNormalised) {
  const Config config = ResolveFile("track.file = \"/srv/tracks/../maps/a.toml\"\n");
  EXPECT_EQ(config.GetPath("track.file"), fs::path("/srv/maps/a.toml"));
}

TEST_F(ConfigTest, RelativePathInSetResolvesAgainstCurrentDirectory) {
  const Config config = Config::Resolve(schema_, std::nullopt, {"track.file=maps/x.toml"});
  EXPECT_EQ(config.GetPath("track.file"), (fs::current_path() / "maps/x.toml").lexically_normal());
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
    EXPECT_THAT(e.what(), HasSubstr("missing.toml: cannot read config file"));
  }
}

TEST_F(ConfigTest, ToTomlRoundTripsExactly) {
  const Config original =
      Config::Resolve(schema_, std::nullopt,
                      {"dt=1e-7", "steer_rate.ratio=2", "vehicle.mass=1234.5678901234567",
                       "steer_rate.speeds_kmh=0.1,0.2,1e-7,2", "sim.threads=64", "sim.realtime=yes",
                       "controller.mode=mpc", "track.file=/tmp/a \"quoted\" dir/t.toml",
                       "run.label=say \"hi\" \\ back\\slash\ttab\nnewline \x01 caf\xc3\xa9"});
  const std::string toml = original.ToToml();
  EXPECT_THAT(toml, HasSubstr("ratio = 2.0"));
  EXPECT_THAT(toml, HasSubstr("dt = 1e-07"));

  const fs::path file = WriteFile("again/resolved.toml", toml);
  const Config reread = Config::Resolve(schema_, file, {});
  EXPECT_TRUE(reread == original) << toml;
  EXPECT_EQ(reread.GetFloat("dt"), 1e-7);
  EXPECT_EQ(reread.GetFloatList("steer_rate.speeds_kmh")[0], 0.1);
  EXPECT_EQ(reread.GetString("run.label"), original.GetString("run.label"));
  EXPECT_EQ(reread.ToToml(), toml);
}

TEST_F(ConfigTest, ToTomlGroupsTablesInSchemaOrderWithComments) {
  const std::string toml = Config::Resolve(schema_, std::nullopt, {}).ToToml();
  EXPECT_EQ(toml.rfind("# teleopsim resolved configuration", 0), 0u);
  EXPECT_THAT(toml, HasSubstr("--config"));
  const auto dt = toml.find("\ndt = 0.01");
  const auto sim = toml.find("\n[sim]\n");
  const auto steer = toml.find("\n[steer_rate]\n");
  const auto track = toml.find("\n[track]\n");
  const auto vehicle = toml.find("\n[vehicle]\n");
  const auto controller = toml.find("\n[controller]\n");
  const auto run = toml.find("\n[run]\n");
  ASSERT_NE(run, std::string::npos);
  EXPECT_LT(dt, sim);
  EXPECT_LT(sim, steer);
  EXPECT_LT(steer, track);
  EXPECT_LT(track, vehicle);
  EXPECT_LT(vehicle, controller);
  EXPECT_LT(controller, run);
  EXPECT_THAT(toml, HasSubstr("# [s] Physics time step"));
  EXPECT_THAT(toml, HasSubstr("speeds_kmh = [0.0, 50.0, 100.0]  # [km/h] Speeds"));
  EXPECT_THAT(toml, HasSubstr("# Steering ratio"));
}

TEST_F(ConfigTest, WriteResolvedCreatesFileInDirectory) {
  const Config config = Config::Resolve(schema_, std::nullopt, {"sim.threads=3"});
  const fs::path out = dir_ / "runs" / "001";
  WriteResolvedConfig(config, out);
  const fs::path written = out / "config.resolved.toml";
  ASSERT_TRUE(fs::exists(written));
  std::ifstream in(written);
  std::stringstream content;
  content << in.rdbuf();
  EXPECT_EQ(content.str(), config.ToToml());
  EXPECT_TRUE(Config::Resolve(schema_, written, {}) == config);
}

TEST_F(ConfigTest, FormatListShowsEveryKeyUnitAndRange) {
  const std::string list = schema_.FormatList();
  for (const auto& key : schema_.keys()) {
    EXPECT_THAT(list, HasSubstr(key.name));
    EXPECT_THAT(list, HasSubstr(key.help));
  }
  EXPECT_THAT(list, HasSubstr("km/h"));
  EXPECT_THAT(list, HasSubstr("kg"));
  EXPECT_THAT(list, HasSubstr("(0, 100]"));
  EXPECT_THAT(list, HasSubstr("[100, 10000]"));
  EXPECT_THAT(list, HasSubstr("[0, 300]"));
  EXPECT_THAT(list, HasSubstr("pid|mpc|manual"));
  EXPECT_THAT(list, HasSubstr(kDefaultTrack));

  // Header plus one line per key, with the help column starting at the same offset everywhere.
  std::istringstream lines(list);
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(lines, line)) {
    rows.push_back(line);
  }
  ASSERT_EQ(rows.size(), schema_.keys().size() + 1);
  const auto help_column = rows[0].find("HELP");
  for (std::size_t i = 0; i < schema_.keys().size(); ++i) {
    EXPECT_EQ(rows[i + 1].find(schema_.keys()[i].help), help_column) << rows[i + 1];
  }
}

TEST_F(ConfigTest, EqualityComparesValues) {
  const Config a = Config::Resolve(schema_, std::nullopt, {});
  const Config b = Config::Resolve(schema_, std::nullopt, {"sim.threads=4"});
  const Config c = Config::Resolve(schema_, std::nullopt, {"sim.threads=5"});
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
}

TEST_F(ConfigTest, GettersRejectUnknownKeysAndWrongTypes) {
  const Config config = Config::Resolve(schema_, std::nullopt, {});
  EXPECT_THROW(config.GetFloat("no.such.key"), std::logic_error);
  EXPECT_THROW(config.GetInt("vehicle.mass"), std::logic_error);
  EXPECT_THROW(config.GetString("track.file"), std::logic_error);
  EXPECT_THROW(config.GetPath("run.label"), std::logic_error);
  EXPECT_EQ(config.GetString("controller.mode"), "pid");  // kEnum reads as a string
}

TEST_F(ConfigTest, ConfigOutlivesItsSchema) {
  const Config config = [] { return Config::Resolve(TestSchema(), std::nullopt, {}); }();
  EXPECT_EQ(config.GetInt("sim.threads"), 4);
}

// ---- layered resolution ----

TEST_F(ConfigTest, PrefixedLayerKeysAreRelativeToThePrefix) {
  const fs::path steer = WriteFile("steer.toml", "ratio = 12.0\nspeeds_kmh = [1, 2]\n");
  const fs::path vehicle = WriteFile("car.toml", "mass = 900.0\n");
  const Config config = Config::Resolve(schema_, {{steer, "steer_rate"}, {vehicle, "vehicle"}}, {});
  EXPECT_EQ(config.GetFloat("steer_rate.ratio"), 12.0);
  EXPECT_THAT(config.GetFloatList("steer_rate.speeds_kmh"), ElementsAre(1.0, 2.0));
  EXPECT_EQ(config.GetFloat("vehicle.mass"), 900.0);
  EXPECT_TRUE(config == ResolveFile("steer_rate.ratio = 12.0\nsteer_rate.speeds_kmh = [1, 2]\n"
                                    "vehicle.mass = 900.0\n"));
}

TEST_F(ConfigTest, LaterLayersOverrideEarlierOnesAndSetsOverrideAll) {
  const fs::path car = WriteFile("car.toml", "mass = 900.0\n");
  const fs::path scenario =
      WriteFile("scenario.toml", "sim.threads = 2\n[vehicle]\nmass = 1000.0\n");
  const std::vector<ConfigLayer> car_first{{car, "vehicle"}, {scenario, ""}};
  EXPECT_EQ(Config::Resolve(schema_, car_first, {}).GetFloat("vehicle.mass"), 1000.0);
  EXPECT_EQ(
      Config::Resolve(schema_, {{scenario, ""}, {car, "vehicle"}}, {}).GetFloat("vehicle.mass"),
      900.0);
  const Config config = Config::Resolve(schema_, car_first, {"vehicle.mass=1100"});
  EXPECT_EQ(config.GetFloat("vehicle.mass"), 1100.0);
  EXPECT_EQ(config.GetInt("sim.threads"), 2);
  EXPECT_TRUE(Config::Resolve(schema_, std::vector<ConfigLayer>{}, {}) ==
              Config::Resolve(schema_, std::nullopt, {}));
  // The single-file form is one absolute layer.
  EXPECT_TRUE(Config::Resolve(schema_, scenario, {"dt=0.5"}) ==
              Config::Resolve(schema_, {{scenario, ""}}, {"dt=0.5"}));
}

TEST_F(ConfigTest, PrefixedLayerErrorsNameFileAndFullKey) {
  auto error = [&](const std::string& content) {
    return LayerError({{WriteFile("car.toml", content), "vehicle"}});
  };
  const std::string car = (dir_ / "car.toml").string();
  EXPECT_THAT(error("\nmass = 50.0\n"),
              HasSubstr(car + ": line 2: key 'vehicle.mass' must be in [100, 10000] kg, got 50"));
  EXPECT_THAT(error("mass = \"heavy\"\n"),
              HasSubstr("key 'vehicle.mass' expects a number in [100, 10000] kg"));
  EXPECT_THAT(error("[wheel]\nradius = 0.3\n"),
              HasSubstr(car + ": line 2: unknown key 'vehicle.wheel.radius'"));
  EXPECT_THAT(error("mas = 900.0\n"), HasSubstr("did you mean 'vehicle.mass'?"));
  EXPECT_THAT(error("vehicle.mass = 900.0\n"),
              HasSubstr("unknown key 'vehicle.vehicle.mass' (keys in this file are relative to "
                        "'vehicle': write 'mass')"));
  EXPECT_THAT(error("[sim]\nthreads = 2\n"),
              HasSubstr("(keys in this file are relative to 'vehicle'; set 'sim.threads' in the "
                        "scenario file or with --set)"));
  EXPECT_THAT(error("mass = = 1\n"), HasSubstr(car + ": line 1, column "));
  // A prefix that is not a table of keys is a programming error, whatever the file says.
  EXPECT_THROW(Config::Resolve(schema_, {{dir_ / "car.toml", "dt"}}, {}), std::logic_error);
  EXPECT_THROW(Config::Resolve(schema_, {{dir_ / "car.toml", "nothing"}}, {}), std::logic_error);
}

TEST_F(ConfigTest, PrefixedLayerMayNotSetItsFileKey) {
  const fs::path file = WriteFile("track.toml", "file = \"other.toml\"\n");
  EXPECT_THAT(
      LayerError({{file, "track"}}),
      HasSubstr(file.string() + ": line 1: key 'track.file' cannot be set in the file it selects"));
  // An absolute layer may set it.
  const fs::path scenario = WriteFile("s.toml", "track.file = \"/t.toml\"\n");
  EXPECT_EQ(Config::Resolve(schema_, {{scenario, ""}}, {}).GetPath("track.file"), "/t.toml");
}

TEST(ConfigSchemaTest, AddRejectsInvalidKeys) {
  ConfigSchema schema;
  schema.Add({.name = "a.x", .type = ConfigType::kFloat, .default_value = 1.0, .min = 0, .max = 2});
  EXPECT_THROW(schema.Add({.name = "a.x", .type = ConfigType::kFloat, .default_value = 1.0}),
               std::logic_error);
  EXPECT_THROW(
      schema.Add({.name = "b", .type = ConfigType::kFloat, .default_value = 3.0, .max = 2}),
      std::logic_error);
  EXPECT_THROW(schema.Add({.name = "c",
                           .type = ConfigType::kFloat,
                           .default_value = 0.0,
                           .min = 0,
                           .min_exclusive = true}),
               std::logic_error);
  EXPECT_THROW(schema.Add({.name = "d", .type = ConfigType::kInt, .default_value = 1.0}),
               std::logic_error);
  EXPECT_THROW(schema.Add({.name = "e",
                           .type = ConfigType::kEnum,
                           .default_value = std::string("z"),
                           .choices = {"a", "b"}}),
               std::logic_error);
  EXPECT_THROW(schema.Add({.name = "a.x.y", .type = ConfigType::kBool, .default_value = true}),
               std::logic_error);
  EXPECT_THROW(schema.Add({.name = "a", .type = ConfigType::kBool, .default_value = true}),
               std::logic_error);
  EXPECT_THROW(schema.Add({.name = "bad name", .type = ConfigType::kBool, .default_value = true}),
               std::logic_error);
  EXPECT_THROW(
      schema.Add(
          {.name = "p", .type = ConfigType::kPath, .default_value = std::string("relative/path")}),
      std::logic_error);
  EXPECT_EQ(schema.keys().size(), 1u);
}

TEST(ConfigSchemaTest, FindAndInsertionOrder) {
  ConfigSchema schema;
  schema.Add({.name = "z", .type = ConfigType::kBool, .default_value = true});
  schema.Add({.name = "a.b", .type = ConfigType::kFloat, .default_value = 2});  // int literal
  ASSERT_NE(schema.Find("a.b"), nullptr);
  EXPECT_EQ(std::get<double>(schema.Find("a.b")->default_value), 2.0);
  EXPECT_EQ(schema.Find("a"), nullptr);
  EXPECT_EQ(schema.Find("nope"), nullptr);
  ASSERT_EQ(schema.keys().size(), 2u);
  EXPECT_EQ(schema.keys()[0].name, "z");
  EXPECT_EQ(schema.keys()[1].name, "a.b");
}

TEST(ConfigSchemaTest, FormatAllowedAndNumbers) {
  EXPECT_EQ(FormatAllowed({.name = "k", .type = ConfigType::kFloat, .min = 0}), "[0, inf)");
  EXPECT_EQ(FormatAllowed({.name = "k", .type = ConfigType::kFloat}), "");
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatTomlValue(2.0), "2.0");
  EXPECT_EQ(FormatTomlValue(std::string("a\"b\\c")), "\"a\\\"b\\\\c\"");
}

}  // namespace
}  // namespace teleopsim::app
