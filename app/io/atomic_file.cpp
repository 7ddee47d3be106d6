#include "app/io/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace teleopsim::app {

namespace {

std::string Reason(int error) {
  return std::strerror(error);
}

// write(2) until done; false with errno set on a failure (ENOSPC, EIO, ...)
bool WriteAll(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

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
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write '" + tmp.string() + "': " + Reason(errno));
  // the data reach the disk before the rename publishes them: a crash leaves the old file or
  // the new one, and a full disk is reported here, not lost in the page cache
  const bool written = WriteAll(fd, content) && ::fsync(fd) == 0;
  const int write_error = errno;
  const bool closed = ::close(fd) == 0;
  if (!written || !closed) {
    const std::string reason = Reason(written ? errno : write_error);
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot write '" + path.string() + "': " + reason);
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

TemporaryFile::TemporaryFile(const std::string& stem, const std::string& suffix,
                             std::string_view content) {
  std::string name =
      (std::filesystem::temp_directory_path() / (stem + "-XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0)
    throw std::runtime_error("cannot create a temporary file '" + name + "': " + Reason(errno));
  path_ = name;
  const bool written = WriteAll(fd, content);
  const int error = errno;
  ::close(fd);
  if (!written) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    throw std::runtime_error("cannot write '" + name + "': " + Reason(error));
  }
}

TemporaryFile::~TemporaryFile() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace teleopsim::app
