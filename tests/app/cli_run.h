#pragma once

// Running the lynxstack command as a user does, for the CLI tests: a
// subprocess through the shell, its stdout, stderr and exit code.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace lynxstack {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string ReadAll(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// ctest runs tests in parallel processes: the pid keeps their files apart.
inline std::string TempPath(const std::string& leaf) {
  return ::testing::TempDir() + "lynxstack_cli_" + std::to_string(getpid()) + "_" + leaf;
}

// Runs `lynxstack ARGS` through the shell (ARGS is pasted as is).
inline CliResult RunCli(const std::string& args) {
  const std::string out = TempPath("stdout"), err = TempPath("stderr");
  const std::string command =
      std::string(LYNXSTACK_CLI) + " " + args + " >" + out + " 2>" + err + " </dev/null";
  const int status = std::system(command.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = ReadAll(out);
  r.err = ReadAll(err);
  return r;
}

inline int CountLines(const std::string& s) {
  int n = 0;
  for (const char c : s) n += c == '\n' ? 1 : 0;
  return n;
}

inline void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace lynxstack
