#include "app/config/config_schema.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "physics/names.h"

namespace teleopsim::app {
namespace {

// Index of the variant alternative each type stores its value in.
std::size_t AlternativeFor(ConfigType type) {
  switch (type) {
    case ConfigType::kBool:
      return 0;
    case ConfigType::kInt:
      return 1;
    case ConfigType::kFloat:
      return 2;
    case ConfigType::kString:
    case ConfigType::kPath:
    case ConfigType::kEnum:
      return 3;
    case ConfigType::kFloatList:
      return 4;
  }
  return 0;
}

// Names are written back as bare TOML keys, so each segment must be a valid bare key.
bool IsValidName(std::string_view name) {
  if (name.empty() || name.front() == '.' || name.back() == '.' ||
      name.find("..") != std::string_view::npos) {
    return false;
  }
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.';
  });
}

bool IsPrefixOf(std::string_view table, std::string_view key) {
  return key.size() > table.size() && key.substr(0, table.size()) == table &&
         key[table.size()] == '.';
}

void AppendTomlString(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          constexpr std::string_view kHex = "0123456789ABCDEF";
          const auto byte = static_cast<unsigned char>(c);
          out += "\\u00";
          out += kHex[byte >> 4];
          out += kHex[byte & 0xf];
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

std::string FormatTomlFloat(double value) {
  std::string text = FormatNumber(value);
  // TOML reads "2" as an integer; keep floats floats.
  if (std::isfinite(value) && text.find_first_of(".e") == std::string::npos) {
    text += ".0";
  }
  return text;
}

bool InRange(const ConfigKey& key, double value) {
  const bool above_min = key.min_exclusive ? value > key.min : value >= key.min;
  return above_min && value <= key.max;
}

// "in [0, 10] m"; a key with no bounds can only be violated by inf or nan.
std::string RangeText(const ConfigKey& key) {
  std::string allowed = FormatAllowed(key);
  if (allowed.empty()) {
    return "finite";
  }
  std::string text = "in " + allowed;
  if (!key.unit.empty()) {
    text += ' ';
    text += key.unit;
  }
  return text;
}

}  // namespace

std::string_view ConfigTypeName(ConfigType type) {
  switch (type) {
    case ConfigType::kBool:
      return "bool";
    case ConfigType::kInt:
      return "int";
    case ConfigType::kFloat:
      return "float";
    case ConfigType::kString:
      return "string";
    case ConfigType::kPath:
      return "path";
    case ConfigType::kFloatList:
      return "float[]";
    case ConfigType::kEnum:
      return "enum";
  }
  return "?";
}

std::string FormatNumber(double value) {
  std::array<char, 64> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string FormatTomlValue(const ConfigValue& value) {
  std::string out;
  if (const auto* b = std::get_if<bool>(&value)) {
    out = *b ? "true" : "false";
  } else if (const auto* i = std::get_if<std::int64_t>(&value)) {
    out = std::to_string(*i);
  } else if (const auto* d = std::get_if<double>(&value)) {
    out = FormatTomlFloat(*d);
  } else if (const auto* s = std::get_if<std::string>(&value)) {
    AppendTomlString(out, *s);
  } else {
    out.push_back('[');  // not out = "[": GCC 12 -O3 reports a false -Wrestrict
    const auto& list = std::get<std::vector<double>>(value);
    for (const double element : list) {
      if (out.size() > 1) {
        out += ", ";
      }
      out += FormatTomlFloat(element);
    }
    out += ']';
  }
  return out;
}

std::string FormatAllowed(const ConfigKey& key) {
  if (key.type == ConfigType::kEnum) {
    std::string out;
    for (const auto& choice : key.choices) {
      if (!out.empty()) {
        out += '|';
      }
      out += choice;
    }
    return out;
  }
  if (key.type == ConfigType::kString && key.is_name) {
    return std::string(physics::kNameRule);
  }
  const bool numeric = key.type == ConfigType::kInt || key.type == ConfigType::kFloat ||
                       key.type == ConfigType::kFloatList;
  if (!numeric || (std::isinf(key.min) && std::isinf(key.max))) {
    return "";
  }
  // Infinite ends are never attained, so they are always written open.
  const bool open_min = key.min_exclusive || std::isinf(key.min);
  const bool open_max = std::isinf(key.max);
  // appended piecewise: GCC 12 -O3 reports a false -Wrestrict for "(" + std::string
  std::string out(1, open_min ? '(' : '[');
  out += FormatNumber(key.min);
  out += ", ";
  out += FormatNumber(key.max);
  out += open_max ? ')' : ']';
  return out;
}

std::optional<std::string> CheckAllowed(const ConfigKey& key, const ConfigValue& value) {
  switch (key.type) {
    case ConfigType::kInt: {
      const auto v = std::get<std::int64_t>(value);
      if (!InRange(key, static_cast<double>(v))) {
        return "must be " + RangeText(key) + ", got " + std::to_string(v);
      }
      break;
    }
    case ConfigType::kFloat: {
      const double v = std::get<double>(value);
      if (!std::isfinite(v) || !InRange(key, v)) {
        return "must be " + RangeText(key) + ", got " + FormatNumber(v);
      }
      break;
    }
    case ConfigType::kFloatList: {
      const auto& list = std::get<std::vector<double>>(value);
      for (std::size_t i = 0; i < list.size(); ++i) {
        if (!std::isfinite(list[i]) || !InRange(key, list[i])) {
          return "must have every element " + RangeText(key) + ", got " + FormatNumber(list[i]) +
                 " at index " + std::to_string(i);
        }
      }
      break;
    }
    case ConfigType::kEnum: {
      const auto& v = std::get<std::string>(value);
      if (std::find(key.choices.begin(), key.choices.end(), v) == key.choices.end()) {
        std::string got;
        AppendTomlString(got, v);
        return "must be one of " + FormatAllowed(key) + ", got " + got;
      }
      break;
    }
    case ConfigType::kString:
      if (key.is_name)
        return physics::NameProblem(std::get<std::string>(value));
      break;
    case ConfigType::kPath:
      if (key.required && std::get<std::string>(value).empty())
        return std::string("must name a file, got an empty path");
      break;
    case ConfigType::kBool:
      break;
  }
  return std::nullopt;
}

void ConfigSchema::Add(ConfigKey key) {
  const std::string where = "config schema key '" + key.name + "': ";
  if (!IsValidName(key.name)) {
    throw std::logic_error(where + "name must be dot-separated [A-Za-z0-9_-] segments");
  }
  if (index_.count(key.name) != 0) {
    throw std::logic_error(where + "duplicate name");
  }
  // A name cannot be both a value and a table in TOML.
  for (const auto& other : keys_) {
    if (IsPrefixOf(other.name, key.name) || IsPrefixOf(key.name, other.name)) {
      throw std::logic_error(where + "conflicts with key '" + other.name +
                             "' (a key cannot also be a table)");
    }
  }
  // `.default_value = 16` picks the integer alternative; accept it for a float key.
  if (key.type == ConfigType::kFloat && std::holds_alternative<std::int64_t>(key.default_value)) {
    key.default_value = static_cast<double>(std::get<std::int64_t>(key.default_value));
  }
  if (key.default_value.index() != AlternativeFor(key.type)) {
    throw std::logic_error(where + "default value does not hold a " +
                           std::string(ConfigTypeName(key.type)));
  }
  if (std::isnan(key.min) || std::isnan(key.max) || key.min > key.max) {
    throw std::logic_error(where + "invalid range");
  }
  if (key.type == ConfigType::kEnum) {
    if (key.choices.empty()) {
      throw std::logic_error(where + "enum without choices");
    }
  } else if (!key.choices.empty()) {
    throw std::logic_error(where + "choices given for a non-enum key");
  }
  if (key.help.find_first_of("\r\n") != std::string::npos ||
      key.unit.find_first_of("\r\n") != std::string::npos) {
    throw std::logic_error(where + "help and unit must be one line");
  }
  if (key.type == ConfigType::kPath) {
    auto& path = std::get<std::string>(key.default_value);
    if (!path.empty()) {
      const std::filesystem::path p(path);
      if (!p.is_absolute()) {
        throw std::logic_error(where + "default path must be absolute");
      }
      path = p.lexically_normal().string();
    }
  }
  if (const auto problem = CheckAllowed(key, key.default_value)) {
    throw std::logic_error(where + "default " + *problem);
  }
  index_.emplace(key.name, keys_.size());
  keys_.push_back(std::move(key));
}

const ConfigKey* ConfigSchema::Find(std::string_view name) const {
  const auto it = index_.find(name);
  return it == index_.end() ? nullptr : &keys_[it->second];
}

std::string ConfigSchema::FormatList() const {
  constexpr std::size_t kColumns = 6;
  using Row = std::array<std::string, kColumns>;
  std::vector<Row> rows;
  rows.reserve(keys_.size() + 1);
  rows.push_back({"KEY", "TYPE", "DEFAULT", "UNIT", "ALLOWED", "HELP"});
  for (const auto& key : keys_) {
    std::string allowed = FormatAllowed(key);
    rows.push_back({key.name, std::string(ConfigTypeName(key.type)),
                    FormatTomlValue(key.default_value), key.unit.empty() ? "-" : key.unit,
                    allowed.empty() ? "-" : std::move(allowed), key.help});
  }
  std::array<std::size_t, kColumns> widths{};
  for (const auto& row : rows) {
    for (std::size_t c = 0; c < kColumns; ++c) {
      widths[c] = std::max(widths[c], row[c].size());
    }
  }
  std::string out;
  for (const auto& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < kColumns; ++c) {
      line += row[c];
      if (c + 1 < kColumns) {
        line.append(widths[c] - row[c].size() + 2, ' ');
      }
    }
    // An empty help column would otherwise leave trailing blanks.
    line.erase(line.find_last_not_of(' ') + 1);
    out += line;
    out += '\n';
  }
  return out;
}

}  // namespace teleopsim::app
