#pragma once

#include <functional>
#include <string>
#include <vector>

namespace teleopsim::app {

// One child process of a sweep: the teleopsim binary with its arguments, its output to a log.
struct Job {
  std::vector<std::string> args;  // after argv[0]
  std::string log_file;           // stdout and stderr of the child
  std::string label;              // for progress lines
};

struct JobsOutcome {
  int failed = 0;       // jobs that exited non-zero
  int unfinished = 0;   // jobs stopped or never started because a stop signal arrived
  int stop_signal = 0;  // that signal, or 0
};

// Runs the jobs in at most `jobs` worker processes of this binary (/proc/self/exe), in order of
// the list. Processes, not threads: each run owns its solver state (MUMPS is not thread-safe).
// `done(index, exit_code)` is called as each finishes. Workers die with this process
// (PR_SET_PDEATHSIG, also when it is killed with SIGKILL). Under a StopSignals installed without
// restarting calls, a stop signal ends the pool: the running workers get SIGTERM, which they
// handle like the signal, and are waited for; no new one starts.
JobsOutcome RunJobs(const std::vector<Job>& list, int jobs,
                    const std::function<void(std::size_t, int)>& done);

}  // namespace teleopsim::app
