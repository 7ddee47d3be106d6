#include "tests/fuzz/fuzz_scratch.h"

#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace teleopsim::fuzz {
namespace {

class Scratch {
 public:
  Scratch() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern =
        (tmp != nullptr && *tmp != '\0' ? std::string(tmp) : std::string("/tmp")) +
        "/teleopsim-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::logic_error("fuzz: cannot create a scratch directory from " + pattern);
    dir_ = pattern;
  }
  ~Scratch() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
};

}  // namespace

std::filesystem::path ScratchDir() {
  static const Scratch scratch;
  return scratch.dir();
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
