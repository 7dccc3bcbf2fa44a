#include "util/OutputDirectory.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace plush {
namespace {

// Whether `path` is `folder` or lies below it (both existing; links followed).
bool within(const fs::path& path, const fs::path& folder) {
  std::error_code error;
  const fs::path a = fs::canonical(path, error);
  if (error) return false;
  const fs::path b = fs::canonical(folder, error);
  if (error) return false;
  auto it = a.begin();
  for (auto jt = b.begin(); jt != b.end(); ++jt, ++it)
    if (it == a.end() || *it != *jt) return false;
  return true;
}

}  // namespace

OutputDirectory::OutputDirectory(const fs::path& directory, const std::vector<std::string>& outputNames,
                                 const std::vector<fs::path>& inputs, const std::vector<std::string>& replacedFolders)
    : directory_(directory) {
  const std::string name = directory.string();
  std::error_code error;
  if (fs::exists(directory, error) && !fs::is_directory(directory, error))
    throw UnusableOutput(name + " is a file, not a directory: choose another output directory");
  created_ = fs::create_directories(directory, error);
  if (error) throw UnusableOutput(name + ": cannot create the output directory (" + error.message() + ")");
  try {
    for (const fs::path& input : inputs) {
      for (const std::string& output : outputNames)
        if (fs::equivalent(input, directory / output, error))
          throw UnusableOutput(input.string() + " is the input, and the run would write its " + output + " over it: " +
                               "choose another output directory");
      for (const std::string& folder : replacedFolders)
        if (within(input, directory / folder))
          throw UnusableOutput(input.string() + " is the input, and it lies in " + (directory / folder).string() +
                               ", which the run replaces: choose another output directory");
    }
    // The lock file shows that the directory can be written, and tells
    // another run that this one writes there.
    lock_ = ::open((directory / kLockName).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_ < 0)
      throw UnusableOutput(name + ": cannot write into the output directory (" + std::strerror(errno) + ")");
    if (::flock(lock_, LOCK_EX | LOCK_NB) != 0) {
      if (errno == EWOULDBLOCK)
        throw UnusableOutput(name + ": another plushlab run is writing into this directory; wait for it or "
                                    "choose another output directory");
      throw UnusableOutput(name + ": cannot lock the output directory (" + std::strerror(errno) + ")");
    }
  } catch (...) {
    release();
    throw;
  }
}

OutputDirectory::~OutputDirectory() { release(); }

void OutputDirectory::release() {
  // The lock goes with the descriptor. The lock file stays where a run
  // wrote: removed, a run starting now could lock a file nobody else sees.
  if (lock_ >= 0) ::close(lock_);
  lock_ = -1;
  if (!created_) return;
  created_ = false;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory_, error))
    if (entry.path().filename() != kLockName) return;
  fs::remove(directory_ / kLockName, error);
  fs::remove(directory_, error);
}

}  // namespace plush
