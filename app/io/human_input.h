#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/io/run_csv.h"
#include "app/sim/closed_loop.h"

namespace teleopsim::app {

// A person's steering recorded by a human-mode run (human_input.csv, kHumanInputHeader), played
// back so the run can be repeated exactly with `teleopsim run --human-input FILE`: the value of
// the latest row at or before the asked time (0 before the first row).
class RecordedHumanInput {
 public:
  // Throws std::runtime_error naming the file and line of a malformed row, a steering value
  // outside [-1, 1] or times that go backwards.
  static RecordedHumanInput Parse(const std::string& text, const std::string& file);
  static RecordedHumanInput Read(const std::filesystem::path& path);

  double At(double t) const;
  HumanSteer AsSteer() const;
  std::size_t size() const { return rows_.size(); }

 private:
  struct Row {
    double t = 0.0;      // s
    double steer = 0.0;  // [-1, 1]
  };
  std::vector<Row> rows_;
};

}  // namespace teleopsim::app
