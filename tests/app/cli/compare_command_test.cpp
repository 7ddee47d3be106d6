// `teleopsim compare`: finished run directories side by side, region by region.
#include <gtest/gtest.h>

#include "app/io/run_comparison.h"
#include "tests/app/run_cli.h"

namespace teleopsim::app {
namespace {

using testing_cli::FreshDir;
using testing_cli::RunTeleopsim;
using testing_cli::Slurp;

const std::filesystem::path kData = TELEOPSIM_TEST_DATA_DIR;

std::filesystem::path RunInto(const std::string& name, const std::string& args) {
  const std::filesystem::path out = FreshDir(name);
  const auto r = RunTeleopsim("run " + args + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

TEST(CompareCommand, TablesTheRegionsOfSeveralRuns) {
  const std::string shortly = " --track " + (kData / "short.toml").string();
  const auto a = RunInto("cmp_a", "--mode delay-stanley --speed 18" + shortly);
  const auto b = RunInto("cmp_b", "--mode smith-stanley --speed 18 --seed 2" + shortly);
  const std::filesystem::path csv = FreshDir("cmp_csv") / "compare.csv";
  const auto r =
      RunTeleopsim("compare " + a.string() + " " + b.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("| region | delay-stanley 18 km/h s1 | smith-stanley 18 km/h s2 |"),
            std::string::npos)
      << r.output;
  const RunSummary sa = ReadRunSummary(a);
  char lap[64];
  std::snprintf(lap, sizeof lap, "| lap | %.3f m, %.1f s |", sa.lap.rms_cte_m, sa.lap.time_s);
  EXPECT_NE(r.output.find(lap), std::string::npos) << r.output;
  for (const char* region : {"| A |", "| B |", "| C |"})
    EXPECT_NE(r.output.find(region), std::string::npos) << region;
  const std::string text = Slurp(csv);
  EXPECT_EQ(text.rfind("run,mode,speed_kmh,seed,region,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 2 * 4);
}

TEST(CompareCommand, RunsOnDifferentTracksOrMissingOnesAreErrors) {
  const auto a = RunInto(
      "cmp_short", "--mode nodelay-stanley --speed 18 --track " + (kData / "short.toml").string());
  const auto b = RunInto("cmp_f8",
                         "--mode nodelay-stanley --speed 18 --set run.max_time_s=5 "
                         "--track " +
                             (testing_cli::kAssets / "tracks/figure8.toml").string());
  auto r = RunTeleopsim("compare " + a.string() + " " + b.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("different tracks"), std::string::npos) << r.output;
  const auto empty = FreshDir("cmp_empty");
  std::filesystem::create_directories(empty);
  r = RunTeleopsim("compare " + empty.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("manifest.json is missing"), std::string::npos) << r.output;
  // a run directory whose file changed since the run is refused too (issue 16, defect 3)
  std::filesystem::resize_file(a / "timeseries.csv", 1000);
  r = RunTeleopsim("compare " + a.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("timeseries.csv does not match manifest.json"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace teleopsim::app
