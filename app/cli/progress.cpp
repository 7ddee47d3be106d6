#include "app/cli/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace teleopsim::app {
namespace {

constexpr std::size_t kPlainLines = 20;

}  // namespace

Progress::Progress(std::string what, std::size_t total)
    : what_(std::move(what)),
      total_(total),
      tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

void Progress::Step(const std::string& note) {
  ++done_;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double eta =
      done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - done_) : 0.0;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? static_cast<int>(kWidth * done_ / total_) : kWidth;
    std::fprintf(stderr, "\r%s [%-*s] %zu/%zu  %.0f s left  %-40.40s", what_.c_str(), kWidth,
                 std::string(static_cast<std::size_t>(filled), '=').c_str(), done_, total_, eta,
                 note.c_str());
  } else if (done_ == total_ || done_ % std::max<std::size_t>(1, total_ / kPlainLines) == 0) {
    // a log gets about kPlainLines lines, whatever the size of the job
    std::fprintf(stderr, "%s %zu/%zu (%.0f s, %.0f s left): %s\n", what_.c_str(), done_, total_,
                 elapsed, eta, note.c_str());
  }
  std::fflush(stderr);
}

void Progress::Finish() {
  if (tty_)
    std::fputc('\n', stderr);
}

}  // namespace teleopsim::app
