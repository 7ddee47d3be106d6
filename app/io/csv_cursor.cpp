#include "app/io/csv_cursor.h"

#include <fstream>
#include <sstream>

namespace teleopsim::app {

std::string ReadText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw std::runtime_error("cannot read " + file.string());
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace teleopsim::app
