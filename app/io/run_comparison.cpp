#include "app/io/run_comparison.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/io/csv_cursor.h"
#include "app/io/run_directory.h"
#include "physics/names.h"

namespace teleopsim::app {

namespace {

// A name from summary.json, which goes unquoted into the comparison's CSV and table.
std::string Name(const nlohmann::json& j, const char* key) {
  std::string name = j.at(key).get<std::string>();
  if (const auto problem = physics::NameProblem(name))
    throw std::runtime_error(std::string("key '") + key + "' " + *problem);
  return name;
}

// A CSV field that may hold any text (a directory's path): quoted when it would split the row.
std::string CsvQuoted(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos)
    return text;
  std::string out = "\"";
  for (const char c : text)
    out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

RegionMetrics MetricsFrom(const nlohmann::json& j) {
  RegionMetrics m;
  m.region = Name(j, "region");
  m.rms_cte_m = j.at("rms_cte_m").get<double>();
  m.max_cte_m = j.at("max_cte_m").get<double>();
  m.max_heading_err_rad = j.at("max_heading_err_rad").get<double>();
  m.time_s = j.at("time_s").get<double>();
  m.mean_speed_mps = j.at("mean_speed_mps").get<double>();
  m.reset = j.at("reset").get<bool>();
  return m;
}

std::string Cell(const RegionMetrics& m) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f m, %.1f s%s", m.rms_cte_m, m.time_s, m.reset ? " R" : "");
  return text;
}

void RequireSameRegions(const std::vector<RunSummary>& runs) {
  for (const RunSummary& r : runs) {
    bool same = r.track == runs.front().track && r.regions.size() == runs.front().regions.size();
    for (std::size_t i = 0; same && i < r.regions.size(); ++i)
      same = r.regions[i].region == runs.front().regions[i].region;
    if (!same) {
      throw std::runtime_error("runs '" + runs.front().dir.string() + "' and '" + r.dir.string() +
                               "' are on different tracks (" + runs.front().track + ", " + r.track +
                               ")");
    }
  }
}

}  // namespace

std::string RunLabel(const RunSummary& r) {
  char text[128];
  std::snprintf(text, sizeof text, "%s %g km/h s%llu", r.mode.c_str(), r.speed_kmh,
                static_cast<unsigned long long>(r.seed));
  return text;
}

RunSummary ReadRunSummary(const std::filesystem::path& dir) {
  VerifyRunDirectory(dir);  // complete, and its files as the run wrote them
  const std::filesystem::path file = dir / "summary.json";
  RunSummary r;
  r.dir = dir;
  const std::string text = ReadText(file, "run summary");
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    r.mode = Name(j, "mode");
    r.speed_kmh = j.at("speed_kmh").get<double>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.track = Name(j, "track");
    r.finished = j.at("finished").get<bool>();
    r.resets = j.at("resets").get<int>();
    r.sim_time_s = j.at("sim_time_s").get<double>();
    r.lap = MetricsFrom(j.at("lap"));
    for (const nlohmann::json& region : j.at("regions"))
      r.regions.push_back(MetricsFrom(region));
  } catch (const std::exception& e) {
    throw std::runtime_error(physics::Printable(file.string(), 200) + ": " + e.what());
  }
  return r;
}

std::string ComparisonTable(const std::vector<RunSummary>& runs) {
  if (runs.empty())
    return "";
  RequireSameRegions(runs);
  // appended piece by piece (GCC 12 misreads chained string sums under -Wrestrict)
  std::string out = "| region |";
  std::string rule = "|---|";
  for (const RunSummary& r : runs) {
    out.append(" ").append(RunLabel(r)).append(" |");
    rule.append("---|");
  }
  out.append("\n").append(rule).append("\n");
  const std::vector<RegionMetrics>& names = runs.front().regions;
  for (std::size_t i = 0; i <= names.size(); ++i) {
    const bool lap = i == names.size();
    out.append("| ").append(lap ? "lap" : names[i].region).append(" |");
    for (const RunSummary& r : runs)
      out.append(" ").append(Cell(lap ? r.lap : r.regions[i])).append(" |");
    out.append("\n");
  }
  return out;
}

std::string ComparisonCsv(const std::vector<RunSummary>& runs) {
  RequireSameRegions(runs);
  std::string out =
      "run,mode,speed_kmh,seed,region,rms_cte_m,max_cte_m,time_s,mean_speed_mps,reset\n";
  for (const RunSummary& r : runs) {
    std::vector<RegionMetrics> rows = r.regions;
    rows.push_back(r.lap);
    for (const RegionMetrics& m : rows) {
      char row[256];
      std::snprintf(row, sizeof row, ",%s,%g,%llu,%s,%.6f,%.6f,%.4f,%.5f,%d\n", r.mode.c_str(),
                    r.speed_kmh, static_cast<unsigned long long>(r.seed), m.region.c_str(),
                    m.rms_cte_m, m.max_cte_m, m.time_s, m.mean_speed_mps, m.reset ? 1 : 0);
      out += CsvQuoted(r.dir.string());
      out += row;
    }
  }
  return out;
}

}  // namespace teleopsim::app
