// Resolving a configuration: defaults, a scenario file, --set overrides in order, prefixed
// layers, paths against their origin, and the resolved values' getters and equality.
#include "app/config/config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/app/config/config_fixture.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using testing_config::ConfigTest;
using testing_config::kDefaultTrack;
using testing_config::TestSchema;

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

}  // namespace
}  // namespace teleopsim::app
