#pragma once

namespace teleopsim::app {

// Runs the `teleopsim` command line. Returns the process exit code: 0 on success, 1 for bad input
// or a failed command (with a message on stderr), 2 for a usage error.
int RunCli(int argc, char** argv);

}  // namespace teleopsim::app
