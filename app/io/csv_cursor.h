#pragma once

#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "physics/input_file.h"

namespace teleopsim::app {

// The whole of a file a run wrote, read once and at most `max_bytes` (physics/input_file.h);
// throws std::runtime_error naming it, its role `what` and why when it cannot be read.
std::string ReadText(const std::filesystem::path& file, std::string_view what = "file",
                     std::size_t max_bytes = physics::kMaxRunOutputBytes);

struct CsvField {
  std::string_view text;
  int column = 1;  // 1-based character column where the field starts
};

// One CSV file being read: splits lines into fields and reports errors at their position.
class CsvCursor {
 public:
  CsvCursor(const std::string& text, const std::string& file)
      : text_(text), file_(physics::Printable(file, 200)) {}

  // The next line's fields; false at the end of the text.
  bool Next(std::vector<CsvField>* fields) {
    if (pos_ >= text_.size())
      return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos)
      end = text_.size();
    std::string_view line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r')
      line.remove_suffix(1);
    pos_ = end + 1;
    ++line_;
    fields->clear();
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::size_t stop = comma == std::string_view::npos ? line.size() : comma;
      fields->push_back({line.substr(start, stop - start), static_cast<int>(start) + 1});
      if (comma == std::string_view::npos)
        break;
      start = comma + 1;
    }
    return true;
  }

  [[noreturn]] void Fail(int column, const std::string& what) const {
    throw std::runtime_error(file_ + ":" + std::to_string(line_) + ":" + std::to_string(column) +
                             ": " + what);
  }

  double Number(const CsvField& f, std::string_view name) const {
    double value = 0.0;
    const char* end = f.text.data() + f.text.size();
    const auto [ptr, ec] = std::from_chars(f.text.data(), end, value);
    if (f.text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) {
      Fail(f.column, "column '" + std::string(name) + "': '" + physics::Printable(f.text) +
                         "' is not a number");
    }
    return value;
  }

  // the index of every name in the header line
  std::vector<std::size_t> Header(const std::vector<std::string_view>& names,
                                  std::size_t* field_count) {
    std::vector<CsvField> fields;
    if (!Next(&fields))
      Fail(1, "the file is empty (no header line)");
    for (std::size_t i = 0; i < fields.size(); ++i) {
      index_.emplace(fields[i].text, i);
    }
    std::vector<std::size_t> out;
    for (const std::string_view name : names) {
      const auto it = index_.find(name);
      if (it == index_.end())
        Fail(1, "the header has no column '" + std::string(name) + "'");
      out.push_back(it->second);
    }
    *field_count = fields.size();
    return out;
  }

  // After Header: the index of a column files may lack (written by a later version).
  std::optional<std::size_t> OptionalColumn(std::string_view name) const {
    const auto it = index_.find(name);
    return it == index_.end() ? std::nullopt : std::optional(it->second);
  }

  void ExpectFields(const std::vector<CsvField>& fields, std::size_t count) const {
    if (fields.size() != count) {
      Fail(1, "expected " + std::to_string(count) + " fields like the header, got " +
                  std::to_string(fields.size()));
    }
  }

 private:
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 0;
  std::map<std::string_view, std::size_t> index_;  // header name -> column
};

}  // namespace teleopsim::app
