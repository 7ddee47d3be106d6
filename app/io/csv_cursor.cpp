#include "app/io/csv_cursor.h"

namespace teleopsim::app {

std::string ReadText(const std::filesystem::path& file, std::string_view what,
                     std::size_t max_bytes) {
  return physics::ReadInputFile(file, what, max_bytes);
}

}  // namespace teleopsim::app
