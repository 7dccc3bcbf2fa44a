// The directory a run writes into, claimed before any computation, so that
// what would fail or do harm at the end is refused at the start: a path
// that is a file, a directory that cannot be written (with the system's
// reason), a directory another run is writing into (a lock file held for
// the run), and an input that the run would write over.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace plush {

/// The output location cannot be used: a bad argument (the CLI's exit 2).
struct UnusableOutput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputDirectory {
 public:
  /// Creates `directory` when missing and claims it; throws UnusableOutput
  /// when it cannot be used, another run holds it, or one of `inputs` is
  /// (through links too) one of `outputNames` in it or lies inside one of
  /// `replacedFolders` there.
  OutputDirectory(const std::filesystem::path& directory, const std::vector<std::string>& outputNames,
                  const std::vector<std::filesystem::path>& inputs,
                  const std::vector<std::string>& replacedFolders = {});
  /// Releases the claim; a directory this claim created and the run left
  /// empty (it failed) is removed again, so a refused run writes nothing.
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  /// The lock file's name: present in a directory while a run writes into it.
  static constexpr const char* kLockName = ".plushlab.lock";

 private:
  void release();

  std::filesystem::path directory_;
  bool created_ = false;
  int lock_ = -1;
};

}  // namespace plush
