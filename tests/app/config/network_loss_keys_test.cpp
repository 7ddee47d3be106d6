// The delay.downlink / delay.uplink loss keys: defaults that keep the paper's lossless links, a
// scenario file's Gilbert-Elliott and outage settings reaching DelayModelConfig per link, bad
// values refused with the file and key named, and outages counting in the experiment id.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/config/config_keys.h"
#include "app/config/run_keys.h"
#include "app/config/vehicle_keys.h"
#include "app/io/experiment_id.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::app {
namespace {

using ::testing::HasSubstr;
using NetworkLossKeys = testing_files::TempDirTest;

TEST_F(NetworkLossKeys, DefaultsAreBernoulliWithoutLossOrOutages) {
  const RunSettings s = RunSettingsFrom(ResolveWithVehicle(BuildSchema(), std::nullopt, {}));
  for (const control::DelayModelConfig* link : {&s.downlink, &s.uplink}) {
    EXPECT_EQ(link->loss_model, control::LossModel::kBernoulli);
    EXPECT_EQ(link->loss_probability, 0.0);
    EXPECT_TRUE(link->outages.empty());
  }
}

TEST_F(NetworkLossKeys, AScenarioSetsEachLinkOnItsOwn) {
  const auto file = WriteFile("net.toml",
                              "[delay.downlink]\n"
                              "loss_model = \"gilbert-elliott\"\n"
                              "ge_p_good_to_bad = 0.01\n"
                              "ge_p_bad_to_good = 0.2\n"
                              "ge_loss_good = 0.001\n"
                              "ge_loss_bad = 0.7\n"
                              "outage_start_s = [12.0, 3.0]\n"
                              "outage_duration_s = [2.0, 0.5]\n"
                              "[delay.uplink]\n"
                              "outage_start_s = [4.0]\n"
                              "outage_duration_s = [1.0]\n");
  const RunSettings s = RunSettingsFrom(ResolveWithVehicle(BuildSchema(), file, {}));
  EXPECT_EQ(s.downlink.loss_model, control::LossModel::kGilbertElliott);
  EXPECT_EQ(s.downlink.ge_p_good_to_bad, 0.01);
  EXPECT_EQ(s.downlink.ge_p_bad_to_good, 0.2);
  EXPECT_EQ(s.downlink.ge_loss_good, 0.001);
  EXPECT_EQ(s.downlink.ge_loss_bad, 0.7);
  ASSERT_EQ(s.downlink.outages.size(), 2u);
  EXPECT_EQ(s.downlink.outages[0].start_s, 12.0);
  EXPECT_EQ(s.downlink.outages[0].duration_s, 2.0);
  EXPECT_EQ(s.downlink.outages[1].start_s, 3.0);
  EXPECT_EQ(s.downlink.outages[1].duration_s, 0.5);
  EXPECT_EQ(s.uplink.loss_model, control::LossModel::kBernoulli);
  ASSERT_EQ(s.uplink.outages.size(), 1u);
  EXPECT_EQ(s.uplink.outages[0].start_s, 4.0);
  EXPECT_EQ(s.uplink.outages[0].duration_s, 1.0);
}

TEST_F(NetworkLossKeys, BadValuesAreRefusedNamingFileKeyAndRange) {
  const auto error = [&](const std::string& text) -> std::string {
    const auto file = WriteFile("bad.toml", text);
    try {
      RunSettingsFrom(ResolveWithVehicle(BuildSchema(), file, {}));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string file = (dir_ / "bad.toml").string();
  EXPECT_THAT(error("[delay.uplink]\nloss_model = \"markov\"\n"),
              HasSubstr(file + ": line 2: key 'delay.uplink.loss_model'"));
  EXPECT_THAT(
      error("[delay.downlink]\nge_p_bad_to_good = 1.5\n"),
      HasSubstr(file + ": line 2: key 'delay.downlink.ge_p_bad_to_good' must be in [0, 1]"));
  EXPECT_THAT(error("[delay.downlink]\nge_loss_bad = -0.1\n"),
              HasSubstr("key 'delay.downlink.ge_loss_bad' must be in [0, 1], got -0.1"));
  EXPECT_THAT(error("[delay.downlink]\noutage_start_s = [-1.0]\noutage_duration_s = [1.0]\n"),
              HasSubstr(file + ": line 2: key 'delay.downlink.outage_start_s' must have every "
                               "element in [0, 86400] s, got -1 at index 0"));
  EXPECT_THAT(error("[delay.uplink]\noutage_start_s = [1.0]\noutage_duration_s = [0.0]\n"),
              HasSubstr(file + ": line 3: key 'delay.uplink.outage_duration_s' must have every "
                               "element in (0, 86400] s, got 0 at index 0"));
  EXPECT_THAT(error("[delay.uplink]\noutage_start_s = [1.0, 5.0]\noutage_duration_s = [1.0]\n"),
              HasSubstr("key 'delay.uplink.outage_duration_s' must have one element per element "
                        "of 'delay.uplink.outage_start_s' (2), got 1"));
}

TEST_F(NetworkLossKeys, AnOutageChangesTheExperimentId) {
  const ConfigSchema schema = BuildSchema();
  const auto id = [&](const std::vector<std::string>& sets) {
    return ExperimentId(ResolveWithVehicle(schema, std::nullopt, sets));
  };
  const std::string none = id({});
  const std::string one =
      id({"delay.downlink.outage_start_s=[3.0]", "delay.downlink.outage_duration_s=[1.0]"});
  const std::string longer =
      id({"delay.downlink.outage_start_s=[3.0]", "delay.downlink.outage_duration_s=[1.5]"});
  const std::string uplink =
      id({"delay.uplink.outage_start_s=[3.0]", "delay.uplink.outage_duration_s=[1.0]"});
  EXPECT_NE(none, one);
  EXPECT_NE(one, longer);
  EXPECT_NE(one, uplink);
  EXPECT_EQ(one,
            id({"delay.downlink.outage_start_s=[3.0]", "delay.downlink.outage_duration_s=[1.0]"}));
}

}  // namespace
}  // namespace teleopsim::app
