// A plushlab pattern run whose outputs several tests only read. Under ctest
// ($PLUSH_TEST_CACHE set, the folder emptied by the fixture test that starts
// every ctest run) the first test to ask runs it and the others of that
// ctest run, in any process, reuse its folder, waiting on a lock while it
// runs; outside ctest each process runs its own.
#pragma once

#include "TestFiles.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace plush::testing {

struct SharedRun {
  std::filesystem::path dir;  // what -o named
  int exitCode = -1;
  std::string log;            // stdout and stderr
};

#ifdef PLUSHLAB_EXE
/// `plushlab pattern MESH -o DIR --no-timings OPTIONS`, run once per ctest
/// run for one MESH file as it is.
inline SharedRun sharedPatternRun(const std::string& mesh, const std::string& options) {
  namespace fs = std::filesystem;
  const std::string arguments = "pattern " + mesh + " --no-timings " + options;
  const char* cache = std::getenv("PLUSH_TEST_CACHE");
  // A mesh a test writes may change between runs: its size and time are in the key.
  std::error_code error;
  const auto size = fs::file_size(mesh, error);
  const auto time = fs::last_write_time(mesh, error).time_since_epoch().count();
  const std::string key =
      std::to_string(std::hash<std::string>{}(arguments + "|" + std::to_string(size) + "|" + std::to_string(time)));
  const fs::path root = cache && *cache ? fs::path(cache) : fs::temp_directory_path();
  const std::string name = cache && *cache ? "run-" + key : "plushlab-run-" + key + "-" + std::to_string(getpid());
  fs::create_directories(root);
  SharedRun run{root / name, -1, ""};
  const fs::path exitFile = root / (name + ".exit"), logFile = root / (name + ".log");
  const int lock = open((root / (name + ".lock")).c_str(), O_CREAT | O_RDWR, 0644);
  if (lock >= 0) flock(lock, LOCK_EX);
  if (!fs::exists(exitFile)) {
    fs::remove_all(run.dir);
    const std::string command = std::string(PLUSHLAB_EXE) + " " + arguments + " -o " + run.dir.string() + " > " +
                                logFile.string() + " 2>&1";
    const int status = std::system(command.c_str());
    std::ofstream(exitFile) << (WIFEXITED(status) ? WEXITSTATUS(status) : 128);
  }
  std::ifstream(exitFile) >> run.exitCode;
  run.log = readFile(logFile);
  if (lock >= 0) close(lock);  // releases the lock
  return run;
}
#endif

}  // namespace plush::testing
