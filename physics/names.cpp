#include "physics/names.h"

#include "physics/input_file.h"

namespace teleopsim::physics {
namespace {

bool Allowed(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '.' || c == '+' || c == '-' || c == ' ';
}

}  // namespace

std::optional<std::string> NameProblem(std::string_view name) {
  std::string why;
  if (name.empty()) {
    why = "empty";
  } else if (name.size() > kMaxNameLength) {
    why = std::to_string(name.size()) + " characters";
  } else if (name.front() == ' ' || name.back() == ' ') {
    why = "a space at an end";
  } else {
    for (std::size_t i = 0; i < name.size() && why.empty(); ++i) {
      if (!Allowed(name[i])) {
        // appended piecewise: GCC 12 -O3 reports a false -Wrestrict for "'" + std::string
        why.append("'").append(Printable(name.substr(i, 1))).append("' at character ");
        why.append(std::to_string(i + 1));
      }
    }
  }
  if (why.empty())
    return std::nullopt;
  std::string problem = "must be ";
  problem.append(kNameRule).append(", got '").append(Printable(name, 32));
  return problem.append("' (").append(why).append(")");
}

}  // namespace teleopsim::physics
