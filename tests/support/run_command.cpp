#include "tests/support/run_command.h"

#include <sys/wait.h>

#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace attendant::testing {

namespace {

// Runs a shell command line; returns its stdout and sets the exit code.
std::string readCommand(const std::string& command, int* exit_code) {
  std::string output;
  *exit_code = -1;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return output;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) output.append(buffer.data(), n);
  const int status = pclose(pipe);
  *exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return output;
}

}  // namespace

CommandOutcome runCommand(const std::string& program, const std::string& arguments) {
  CommandOutcome outcome;
  outcome.output = readCommand(program + " " + arguments + " 2>&1", &outcome.exit_code);
  return outcome;
}

SeparateOutcome runCommandSeparately(const std::string& program, const std::string& arguments) {
  SeparateOutcome outcome;
  char err_path[] = "/tmp/attendant-test-stderr-XXXXXX";
  const int fd = mkstemp(err_path);
  if (fd < 0) return outcome;
  close(fd);
  outcome.out = readCommand(program + " " + arguments + " 2>" + err_path, &outcome.exit_code);
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  outcome.err = text.str();
  std::remove(err_path);
  return outcome;
}

}  // namespace attendant::testing
