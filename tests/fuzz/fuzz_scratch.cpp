#include "tests/fuzz/fuzz_scratch.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "tests/scratch_dir.h"

namespace teleopsim::fuzz {

std::filesystem::path ScratchDir() {
  static const testing_files::ProcessScratch scratch("teleopsim-fuzz");
  return scratch.path();
}

std::filesystem::path WriteScratch(std::string_view relative, const std::uint8_t* data,
                                   std::size_t size) {
  const std::filesystem::path path = ScratchDir() / relative;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out)
    throw std::logic_error("fuzz: cannot write " + path.string());
  return path;
}

}  // namespace teleopsim::fuzz
