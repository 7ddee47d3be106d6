// WriteFileAtomic on a full disk: the error names the file and says why (errno's text), and
// neither the file nor its temporary is left (issue 16, defect 10).
#include "app/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace teleopsim::app {
namespace {

namespace fs = std::filesystem;

// In a child with its own mount namespace, a 64 KiB tmpfs; 0 pass, 1 fail, 77 cannot mount.
int WriteOnATinyDisk(const fs::path& mount_point) {
  if (unshare(CLONE_NEWNS) != 0 || mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) ||
      mount("tmpfs", mount_point.c_str(), "tmpfs", 0, "size=64k") != 0) {
    return 77;
  }
  const fs::path file = mount_point / "timeseries.csv";
  try {
    WriteFileAtomic(file, std::string(1 << 20, 'x'));
  } catch (const std::runtime_error& e) {
    const std::string message = e.what();
    const bool named = message.find(file.string()) != std::string::npos;
    const bool why = message.find("No space left on device") != std::string::npos;
    const bool clean = fs::is_empty(mount_point);
    if (!named || !why || !clean)
      std::fprintf(stderr, "message: %s; left: %d\n", message.c_str(), clean ? 0 : 1);
    return named && why && clean ? 0 : 1;
  }
  std::fprintf(stderr, "1 MiB written to a 64 KiB disk without an error\n");
  return 1;
}

TEST(AtomicFile, AFullDiskIsReportedWithTheReasonAndLeavesNothing) {
  char name[] = "/tmp/atomic_file_test_XXXXXX";
  ASSERT_NE(mkdtemp(name), nullptr);
  const pid_t child = fork();
  if (child == 0)
    _exit(WriteOnATinyDisk(name));
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  fs::remove_all(name);
  ASSERT_TRUE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 77)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root or a user namespace)";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

}  // namespace
}  // namespace teleopsim::app
