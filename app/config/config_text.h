#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "app/config/config_schema.h"

// Text helpers shared by Config's file and --set layers.
namespace teleopsim::app::config_text {

// `text` without leading and trailing blanks and tabs.
std::string_view Trim(std::string_view text);

// `text` as an absolute, lexically normal path, relative ones taken against `base_dir`; "" stays
// "".
std::string AbsolutePath(std::string_view text, const std::filesystem::path& base_dir);

// `value` as an int64 when it is integral and in range (1e3, 2.0), else nullopt.
std::optional<std::int64_t> ExactInt64(double value);

// A --set value for `key`: "true"/"yes"/"on"/"1", integers, numbers, "14,16" or "[14, 16]" lists,
// strings as given, paths against the current directory. nullopt when the text does not spell a
// value of the key's type; the range is not checked.
std::optional<ConfigValue> ParseValue(const ConfigKey& key, std::string_view text);

}  // namespace teleopsim::app::config_text
