#pragma once
// Runs the dustagg executable as a user would, capturing stdout+stderr.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace dustagg::testing {

struct CommandResult {
  int rc;
  std::string out;
};

inline CommandResult run_dustagg(const std::string& args) {
  const std::string cmd = std::string(DUSTAGG_BINARY) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = pclose(p);
  return {WEXITSTATUS(status), out};
}

}  // namespace dustagg::testing
