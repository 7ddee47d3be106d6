#include "app/cli/process_pool.h"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <map>
#include <stdexcept>

#include "app/io/stop_signals.h"

namespace teleopsim::app {
namespace {

pid_t Spawn(const Job& job) {
  std::vector<std::string> storage = {"teleopsim"};
  storage.insert(storage.end(), job.args.begin(), job.args.end());
  std::vector<char*> argv;
  for (std::string& a : storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    throw std::runtime_error("cannot start a worker process for " + job.label + ": " +
                             std::strerror(errno));
  }
  if (pid == 0) {
    // the child: only async-signal-safe calls until exec
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent)
      _exit(127);  // the parent died before the line above
    const int log = open(job.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (log < 0)
      _exit(127);
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    close(log);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

JobsOutcome RunJobs(const std::vector<Job>& list, int jobs,
                    const std::function<void(std::size_t, int)>& done) {
  std::map<pid_t, std::size_t> running;
  std::size_t next = 0;
  JobsOutcome outcome;
  bool forwarded = false;
  while ((next < list.size() && outcome.stop_signal == 0) || !running.empty()) {
    while (outcome.stop_signal == 0 && next < list.size() &&
           static_cast<int>(running.size()) < jobs) {
      running[Spawn(list[next])] = next;
      ++next;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    outcome.stop_signal = StopSignals::Received();
    if (outcome.stop_signal != 0 && !forwarded) {
      for (const auto& [worker, index] : running)
        kill(worker, SIGTERM);
      forwarded = true;
    }
    if (pid < 0) {
      if (errno == EINTR)
        continue;
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end())
      continue;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    if (code != 0 && forwarded)
      ++outcome.unfinished;  // stopped by the forwarded signal
    else if (code != 0)
      ++outcome.failed;
    done(it->second, code);
    running.erase(it);
  }
  outcome.unfinished += static_cast<int>(list.size() - next);
  return outcome;
}

}  // namespace teleopsim::app
