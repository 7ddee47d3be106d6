#include "app/io/human_input.h"

#include <algorithm>

#include "app/io/csv_cursor.h"

namespace teleopsim::app {

RecordedHumanInput RecordedHumanInput::Parse(const std::string& text, const std::string& file) {
  CsvCursor csv(text, file);
  std::size_t count = 0;
  const std::vector<std::size_t> column = csv.Header({"t", "steer"}, &count);
  RecordedHumanInput input;
  std::vector<CsvField> fields;
  while (csv.Next(&fields)) {
    if (fields.size() == 1 && fields[0].text.empty())
      continue;  // the blank line after the last row
    csv.ExpectFields(fields, count);
    Row row{csv.Number(fields[column[0]], "t"), csv.Number(fields[column[1]], "steer")};
    if (row.steer < -1.0 || row.steer > 1.0) {
      csv.Fail(
          fields[column[1]].column,
          "column 'steer': " + physics::Printable(fields[column[1]].text) + " is outside [-1, 1]");
    }
    if (!input.rows_.empty() && row.t < input.rows_.back().t)
      csv.Fail(fields[column[0]].column, "column 't': times go backwards");
    input.rows_.push_back(row);
  }
  return input;
}

RecordedHumanInput RecordedHumanInput::Read(const std::filesystem::path& path) {
  return Parse(ReadText(path, "human input", physics::kMaxInputBytes), path.string());
}

double RecordedHumanInput::At(double t) const {
  // rows are logged at the operator ticks with 3 decimals: a row at t counts at t
  constexpr double kSlack_s = 1e-6;
  const auto next = std::upper_bound(rows_.begin(), rows_.end(), t + kSlack_s,
                                     [](double time, const Row& r) { return time < r.t; });
  return next == rows_.begin() ? 0.0 : (next - 1)->steer;
}

HumanSteer RecordedHumanInput::AsSteer() const {
  return [input = *this](double t) { return input.At(t); };
}

}  // namespace teleopsim::app
