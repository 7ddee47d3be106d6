#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

// The names that input files give and outputs repeat: track, region and vehicle names go
// unquoted into CSV fields (regions.csv, summary.csv, compare --csv) and into JSON, file names and
// the HUD. One rule for all of them keeps every output parseable (docs/design.md section 11).
namespace teleopsim::physics {

inline constexpr std::size_t kMaxNameLength = 64;
// for messages and the documentation
inline constexpr std::string_view kNameRule =
    "1-64 characters of A-Z a-z 0-9 _ . + - and inner spaces";

// Why `name` breaks the rule ("must be 1-64 characters of ..., got 'a,b' (',' at character 2)"),
// nullopt when it keeps it. The name is quoted with Printable, so the reason is safe to show.
std::optional<std::string> NameProblem(std::string_view name);

}  // namespace teleopsim::physics
