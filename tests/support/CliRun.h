// Running a program as the shell would, for the end-to-end tests.
#pragma once

#include <array>
#include <cstdio>
#include <memory>
#include <string>
#include <sys/wait.h>

namespace plush::testing {

struct CliRun {
  int exitCode;
  std::string output;  // stdout and stderr
};

/// `line` as the shell runs it, with its exit code and what it printed.
inline CliRun runCommand(const std::string& line) {
  const std::string command = line + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe.get())) > 0) out.append(buf.data(), n);
  const int status = pclose(pipe.release());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), out};
}

#ifdef PLUSHLAB_EXE
/// plushlab with `args`, as the shell runs it.
inline CliRun runPlushlab(const std::string& args) { return runCommand(std::string(PLUSHLAB_EXE) + " " + args); }
#endif

}  // namespace plush::testing
