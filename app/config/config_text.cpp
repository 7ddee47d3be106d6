#include "app/config/config_text.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

namespace teleopsim::app::config_text {
namespace {

// 2^63: doubles at or beyond it do not fit in an int64.
constexpr double kInt64Limit = 9223372036854775808.0;

// from_chars rejects a leading '+', which users write naturally.
std::string_view StripPlus(std::string_view text) {
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  return text;
}

std::optional<double> ParseDouble(std::string_view text) {
  text = StripPlus(Trim(text));
  double value = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

std::optional<std::int64_t> ParseInt(std::string_view text) {
  const std::string_view digits = StripPlus(Trim(text));
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (!digits.empty() && ec == std::errc() && ptr == digits.data() + digits.size()) {
    return value;
  }
  // 1e3 or 2.0 are integral, so accept them for an integer key.
  const auto number = ParseDouble(text);
  return number ? ExactInt64(*number) : std::nullopt;
}

std::optional<bool> ParseBool(std::string_view text) {
  std::string lower(Trim(text));
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "true" || lower == "1" || lower == "yes" || lower == "on") {
    return true;
  }
  if (lower == "false" || lower == "0" || lower == "no" || lower == "off") {
    return false;
  }
  return std::nullopt;
}

// "14,16,18" or "[14, 16, 18]"; "" and "[]" are the empty list.
std::optional<std::vector<double>> ParseList(std::string_view text) {
  text = Trim(text);
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    text = Trim(text.substr(1, text.size() - 2));
  }
  std::vector<double> list;
  if (text.empty()) {
    return list;
  }
  while (true) {
    const auto comma = text.find(',');
    const auto element = ParseDouble(text.substr(0, comma));
    if (!element) {
      return std::nullopt;
    }
    list.push_back(*element);
    if (comma == std::string_view::npos) {
      return list;
    }
    text.remove_prefix(comma + 1);
  }
}

}  // namespace

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t");
  return text.substr(first, last - first + 1);
}

std::string AbsolutePath(std::string_view text, const std::filesystem::path& base_dir) {
  if (text.empty()) {
    return {};
  }
  const std::filesystem::path path(text);
  return (path.is_absolute() ? path : base_dir / path).lexically_normal().string();
}

std::optional<std::int64_t> ExactInt64(double value) {
  if (std::trunc(value) == value && value >= -kInt64Limit && value < kInt64Limit) {
    return static_cast<std::int64_t>(value);
  }
  return std::nullopt;
}

std::optional<ConfigValue> ParseValue(const ConfigKey& key, std::string_view text) {
  switch (key.type) {
    case ConfigType::kBool:
      return ParseBool(text);
    case ConfigType::kInt:
      return ParseInt(text);
    case ConfigType::kFloat:
      return ParseDouble(text);
    case ConfigType::kFloatList:
      return ParseList(text);
    case ConfigType::kString:
    case ConfigType::kEnum:
      return std::string(text);
    case ConfigType::kPath:
      return AbsolutePath(text, std::filesystem::current_path());
  }
  return std::nullopt;
}

}  // namespace teleopsim::app::config_text
