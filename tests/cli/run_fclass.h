// Runs the built `fclass` program for end-to-end tests and captures what it printed.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fclass::test {

struct RunResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Runs the shell command `command` and captures its output.
inline RunResult runCommand(const std::string& command) {
  // ctest runs test cases in parallel processes: each run gets its own capture files.
  static int calls = 0;
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("fclass_test_cli_run_" + std::to_string(::getpid()) + "_" + std::to_string(calls++));
  std::filesystem::create_directories(dir);
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  const std::string cmd = command + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  std::filesystem::remove_all(dir);
  return r;
}

/// Runs `FCLASS_BINARY_DIR/tools/fclass ARGS` through the shell (ARGS is shell text).
inline RunResult runFclass(const std::string& args) {
  return runCommand(std::string(FCLASS_BINARY_DIR) + "/tools/fclass " + args);
}

}  // namespace fclass::test
