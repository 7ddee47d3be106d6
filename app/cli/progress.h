#pragma once

#include <chrono>
#include <string>

namespace teleopsim::app {

// Progress of long work on stderr: a bar redrawn in place when stderr is a terminal, plain
// lines otherwise (logs, CI).
class Progress {
 public:
  Progress(std::string what, std::size_t total);
  // one more item done; `note` says which
  void Step(const std::string& note);
  void Finish();

 private:
  std::string what_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace teleopsim::app
