#pragma once
// Runs the teleopsim binary the way a user does, for the end-to-end command tests.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/scratch_dir.h"

namespace teleopsim::testing_cli {

namespace fs = std::filesystem;
inline const fs::path kAssets = TELEOPSIM_ASSET_DIR;

struct RunResult {
  int exit_code;
  std::string output;  // stdout and stderr
};

// `script` in sh, stdout and stderr together
inline RunResult RunShell(const std::string& script) {
  FILE* pipe = popen(("{ " + script + "; } 2>&1").c_str(), "r");
  std::string output;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr)
    output += buffer;
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline RunResult RunTeleopsim(const std::string& args) {
  return RunShell(std::string(TELEOPSIM_BINARY) + " " + args);
}

inline std::string Slurp(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string FirstLine(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

inline fs::path FreshDir(const std::string& name) {
  const fs::path dir = testing_files::ScratchDir() / ("cli_" + name);
  fs::remove_all(dir);
  return dir;
}

}  // namespace teleopsim::testing_cli
