#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace teleopsim::app {

enum class ConfigType { kBool, kInt, kFloat, kString, kPath, kFloatList, kEnum };

// kPath, kString and kEnum hold std::string; kFloatList holds std::vector<double>.
using ConfigValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>>;

// Every member has an initializer so designated initializers may omit any of them warning-free.
struct ConfigKey {
  std::string name{};  // dotted key, e.g. "track.file", "steer_rate.speeds_kmh"
  ConfigType type = ConfigType::kFloat;
  ConfigValue default_value{};
  std::string unit{};  // e.g. "m", "km/h", "deg/s"; empty when dimensionless
  // Allowed range for kInt, kFloat and every element of kFloatList.
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;          // (min, max] instead of [min, max]
  std::vector<std::string> choices{};  // kEnum only
  // kString only: a name that outputs repeat (vehicle.name), so it keeps physics/names.h's rule
  bool is_name = false;
  bool required = false;  // kPath only: may not be empty (the file is always read)
  std::string help{};     // one line
};

class ConfigSchema {
 public:
  // Throws std::logic_error on a duplicate or malformed name, a name that is also the table
  // prefix of another key, a default of the wrong type or outside its own range, or a multi-line
  // help/unit. Path defaults are stored lexically normalised; they must be absolute or empty
  // (empty meaning "not set").
  void Add(ConfigKey key);
  const ConfigKey* Find(std::string_view name) const;           // nullptr if unknown
  const std::vector<ConfigKey>& keys() const { return keys_; }  // in insertion order
  // Aligned table with a header row and one line per key: key, type, default, unit, allowed
  // range or choices, help.
  std::string FormatList() const;

 private:
  std::vector<ConfigKey> keys_;
  std::map<std::string, std::size_t, std::less<>> index_;
};

// Helpers shared by the schema listing and Config's parsing and error messages.

// "bool", "int", "float", "string", "path", "float[]", "enum".
std::string_view ConfigTypeName(ConfigType type);
// Shortest text that parses back to exactly `value` ("0.1", "1e-07", "2").
std::string FormatNumber(double value);
// The value as a TOML literal; floats always carry a '.' or exponent so they stay floats.
std::string FormatTomlValue(const ConfigValue& value);
// "[0, 10]", "(0, 100]", "[0, inf)", "a|b|c"; empty when anything is allowed. No unit.
std::string FormatAllowed(const ConfigKey& key);
// Why `value` is not allowed for `key` ("must be in (0, 100], got -3"), nullopt when it is.
// Assumes `value` already holds the alternative that key.type uses.
std::optional<std::string> CheckAllowed(const ConfigKey& key, const ConfigValue& value);

}  // namespace teleopsim::app
