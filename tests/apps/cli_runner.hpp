#pragma once
// Runs the granet executable as a user would, capturing its output and exit code.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace granet {

struct CommandResult {
  int exit_code;
  std::string out;
};

namespace testing {

/// Runs a shell command; stdout is captured, and stderr too when `with_stderr`.
inline CommandResult run(const std::string& command, bool with_stderr = false) {
  const std::string full = command + (with_stderr ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(full.c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

inline std::string granet_command(const std::string& arguments) { return std::string(GRANET_EXECUTABLE) + " " + arguments; }

}  // namespace testing
}  // namespace granet
