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

// Runs the jobs in at most `jobs` worker processes of this binary (/proc/self/exe), in order of
// the list. Processes, not threads: each run owns its solver state (MUMPS is not thread-safe).
// `done(index, exit_code)` is called as each finishes. Returns the number that failed.
int RunJobs(const std::vector<Job>& list, int jobs,
            const std::function<void(std::size_t, int)>& done);

}  // namespace teleopsim::app
