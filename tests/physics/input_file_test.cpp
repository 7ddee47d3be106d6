// The one bounded reader every input goes through, and the name rule of physics/names.h.
#include "physics/input_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>
#include <thread>

#include "physics/names.h"
#include "tests/temp_dir_test.h"

namespace teleopsim::physics {
namespace {

using testing_files::TempDirTest;

class InputFileTest : public TempDirTest {};

std::string ErrorOf(const std::filesystem::path& file, std::size_t max_bytes = kMaxInputBytes) {
  try {
    ReadInputFile(file, "track file", max_bytes);
  } catch (const InputFileError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was read";
  return "";
}

TEST_F(InputFileTest, ReadsAPipeWholeAndOnce) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  const std::string text = "name = \"pipe\"\n";
  ASSERT_EQ(::write(fds[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fds[1]);
  EXPECT_EQ(ReadInputFile("/dev/fd/" + std::to_string(fds[0]), "track file"), text);
  ::close(fds[0]);
}

TEST_F(InputFileTest, ReadsAFifoOnceItsWriterWrites) {
  const std::filesystem::path fifo = dir_ / "input.fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::thread writer([&] { WriteFile("input.fifo", "a = 1\n"); });
  EXPECT_EQ(ReadInputFile(fifo, "config file"), "a = 1\n");
  writer.join();
}

TEST_F(InputFileTest, RefusesWhatItCannotReadNamingPathAndReason) {
  EXPECT_EQ(ErrorOf(dir_), dir_.string() + ": is a directory, not a track file");
  EXPECT_EQ(
      ErrorOf(dir_ / "missing.toml"),
      (dir_ / "missing.toml").string() + ": cannot open track file: No such file or directory");
  // an endless input ends at the limit instead of exhausting memory
  EXPECT_EQ(ErrorOf("/dev/zero", 1 << 20),
            "/dev/zero: track file is larger than the limit of 1 MiB");
  const std::filesystem::path exact = WriteFile("exact.toml", std::string(1024, 'x'));
  EXPECT_EQ(ReadInputFile(exact, "track file", 1024).size(), 1024u);
  EXPECT_EQ(ErrorOf(exact, 1023),
            exact.string() + ": track file is larger than the limit of 1023 bytes");
}

TEST(Printable, EscapesControlAndInvalidBytesKeepsUtf8AndTruncates) {
  EXPECT_EQ(Printable(std::string("a\0b\n\x7f", 5)), "a\\x00b\\x0a\\x7f");
  EXPECT_EQ(Printable("caf\xc3\xa9 \xff\\"), "caf\xc3\xa9 \\xff\\\\");
  EXPECT_EQ(Printable(std::string(100, 'y'), 10), std::string(10, 'y') + "...");
  // a UTF-8 sequence cut by the limit is escaped, never left half
  EXPECT_EQ(Printable("ab\xc3\xa9", 3), "ab\\xc3...");
}

TEST(NameRule, AllowsTheDocumentedSetOnly) {
  for (const char* good : {"A", "paper", "figure8", "north east", "v1.2+b_c-d"})
    EXPECT_EQ(NameProblem(good), std::nullopt) << good;
  const std::string rule = std::string(kNameRule);
  EXPECT_EQ(NameProblem("a,b"), "must be " + rule + ", got 'a,b' (',' at character 2)");
  EXPECT_EQ(NameProblem("a\"b"), "must be " + rule + ", got 'a\"b' ('\"' at character 2)");
  EXPECT_EQ(NameProblem("a\nb"), "must be " + rule + ", got 'a\\x0ab' ('\\x0a' at character 2)");
  EXPECT_EQ(NameProblem(""), "must be " + rule + ", got '' (empty)");
  EXPECT_EQ(NameProblem(" A"), "must be " + rule + ", got ' A' (a space at an end)");
  EXPECT_NE(NameProblem(std::string(kMaxNameLength + 1, 'a'))->find("(65 characters)"),
            std::string::npos);
  EXPECT_EQ(NameProblem(std::string(kMaxNameLength, 'a')), std::nullopt);
}

}  // namespace
}  // namespace teleopsim::physics
