// End to end: `teleopsim tune` on a three-gain grid over region A of the short track. The Stanley
// grid's ends are 20x below and above its middle, k = 1 (the tuned gains are ~1-2, design.md
// section 6.2), so the least RMS is the middle gain (measured 0.029 m against 0.078 m and 0.074 m,
// none reset); the table written must hold it.
#include <gtest/gtest.h>

#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/run_cli.h"

namespace {

using namespace teleopsim::testing_cli;

const fs::path kShort = fs::path(TELEOPSIM_TEST_DATA_DIR) / "short.toml";

struct CurveRow {
  double gain, rms, max;
  bool reset;
};

// tuning_<driver>.csv: speed_kmh,gain,rms_cte_m,max_cte_m,reset
std::vector<CurveRow> ReadCurve(const fs::path& file) {
  std::istringstream in(Slurp(file));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "speed_kmh,gain,rms_cte_m,max_cte_m,reset");
  std::vector<CurveRow> rows;
  while (std::getline(in, line)) {
    CurveRow row{};
    int reset = 0;
    double speed = 0.0;
    EXPECT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%d", &speed, &row.gain, &row.rms, &row.max,
                          &reset),
              5)
        << line;
    row.reset = reset != 0;
    rows.push_back(row);
  }
  return rows;
}

// the single gain of a one-speed gains table: "gains = [x]"
double TableGain(const fs::path& file) {
  const std::string text = Slurp(file);
  const std::size_t at = text.find("gains = [");
  EXPECT_NE(at, std::string::npos) << text;
  return at == std::string::npos ? 0.0 : std::stod(text.substr(at + 9));
}

TEST(TuneCommand, PicksTheGainWithTheLeastRmsError) {
  const fs::path out = FreshDir("tune");
  const fs::path gains = out / "gains" / "stanley.toml";
  fs::create_directories(gains.parent_path());
  const RunResult r = RunTeleopsim(
      "tune --driver stanley --speeds 20 --points 3 --set track.file=" + kShort.string() +
      " --set driver.stanley.gains_file=" + gains.string() + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<CurveRow> rows = ReadCurve(out / "tuning_stanley.csv");
  ASSERT_EQ(rows.size(), 3u);
  // the log-spaced grid of k over [0.05, 20]
  EXPECT_NEAR(rows[0].gain, 0.05, 1e-9);
  EXPECT_NEAR(rows[1].gain, 1.0, 1e-9);
  EXPECT_NEAR(rows[2].gain, 20.0, 1e-9);
  // the known minimum: the middle gain tracks better than either end, and no run was reset
  for (const CurveRow& row : rows)
    EXPECT_FALSE(row.reset) << row.gain;
  EXPECT_LT(rows[1].rms, rows[0].rms);
  EXPECT_LT(rows[1].rms, rows[2].rms);
  // and that is the gain written, to the gains file and to the output's copy
  EXPECT_NEAR(TableGain(gains), rows[1].gain, 1e-5 * rows[1].gain);
  EXPECT_EQ(Slurp(gains), Slurp(out / "stanley.toml"));
}

}  // namespace
