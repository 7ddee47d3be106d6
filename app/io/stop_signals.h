#pragma once
// SIGINT, SIGTERM and SIGHUP as a request to stop (Ctrl-C, `kill`, a closed terminal, a batch
// scheduler's preemption): while a StopSignals lives, each only records that it arrived, so a run
// or sweep can end cleanly, leave its outputs whole, and exit with 128 + the signal's number. A
// second signal of the same kind kills at once (for a stuck process); a signal that was ignored
// when it was installed (nohup) stays ignored. Instances nest (a run's around its video's): the
// outermost installs the handlers and restores the previous ones. One thread only.

#include <stdexcept>
#include <string>

namespace teleopsim::app {

// Thrown where a run notices a stop signal; carries the simulated time reached and the signal.
class Interrupted : public std::runtime_error {
 public:
  Interrupted(double t_s, int signal_number);
  double t_s() const { return t_s_; }
  int signal_number() const { return signal_number_; }

 private:
  double t_s_;
  int signal_number_;
};

class StopSignals {
 public:
  // `restart_calls`: interrupted system calls resume (a video encoder's pipe writes) or fail
  // with EINTR (a sweep's waitpid, which must notice the signal).
  explicit StopSignals(bool restart_calls = true);
  ~StopSignals();  // the previous handlers back
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The first stop signal that arrived, or 0.
  static int Received();
  // "SIGTERM" for SIGTERM.
  static std::string Name(int signal_number);
  // The shell's convention for a death by that signal: 128 + its number.
  static int ExitCode(int signal_number) { return 128 + signal_number; }
};

}  // namespace teleopsim::app
