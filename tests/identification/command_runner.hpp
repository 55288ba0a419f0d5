// Running a command-line tool from a test as a user would: its stdout and stderr into a
// file, its exit status back (-1 when it did not exit normally), and the file read back.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <sys/wait.h>

namespace tauguard::test {

inline int run_command(const std::string& exe, const std::string& args, const std::string& out) {
  const std::string cmd = exe + " " + args + " > " + out + " 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace tauguard::test
