// The resolved file (config.resolved.toml) and the schema it is written from: TOML output that
// reads back exactly, the key list, and the schema's own checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/config/config.h"
#include "app/config/config_schema.h"
#include "app/io/run_output.h"
#include "tests/app/config/config_fixture.h"

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing_config::ConfigTest;
using testing_config::kDefaultTrack;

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
