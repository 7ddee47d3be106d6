#include "app/io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace teleopsim::app {

void WriteFileAtomic(const std::filesystem::path& path, std::string_view content) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.has_parent_path()) {
    fs::create_directories(path.parent_path(), ec);
    if (ec) {
      throw std::runtime_error("cannot create directory '" + path.parent_path().string() +
                               "': " + ec.message());
    }
  }
  // the pid keeps parallel writers of the same file from sharing a temporary
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot write '" + tmp.string() + "': " + std::strerror(errno));
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.close();
    if (!out) {
      const std::string reason = std::strerror(errno);  // ENOSPC, EFBIG, EIO: say which
      fs::remove(tmp, ec);
      throw std::runtime_error("cannot write '" + tmp.string() + "': " + reason);
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename '" + tmp.string() + "' to '" + path.string() +
                             "': " + reason);
  }
}

void RequireWritableDirectory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::filesystem::path probe = dir / ".teleopsim_write_test";
  FILE* f = ec ? nullptr : std::fopen(probe.c_str(), "w");
  if (f == nullptr) {
    throw std::runtime_error("output directory '" + dir.string() + "' is not writable" +
                             (ec ? ": " + ec.message() : ""));
  }
  std::fclose(f);
  std::filesystem::remove(probe, ec);
}

}  // namespace teleopsim::app
