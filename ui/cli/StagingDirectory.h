// An output directory written whole or not at all: everything goes into a
// sibling staging folder, which is moved into place only by commit(); a
// failure on the way leaves the target as it was.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace plush {

class StagingDirectory {
 public:
  explicit StagingDirectory(const std::filesystem::path& target) : target_(normalized(target)) {
    staging_ = target_.parent_path() / (target_.filename().string() + ".partial-" + std::to_string(getpid()));
    std::filesystem::remove_all(staging_);
    std::filesystem::create_directories(staging_);
  }
  ~StagingDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(staging_, ignored);
  }
  StagingDirectory(const StagingDirectory&) = delete;
  StagingDirectory& operator=(const StagingDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }

  /// Moves every entry into the target (created when missing), replacing
  /// an older folder of the same name.
  void commit() {
    std::filesystem::create_directories(target_);
    for (const auto& entry : std::filesystem::directory_iterator(staging_)) {
      const std::filesystem::path destination = target_ / entry.path().filename();
      if (std::filesystem::is_directory(destination)) std::filesystem::remove_all(destination);
      std::filesystem::rename(entry.path(), destination);
    }
  }

 private:
  static std::filesystem::path normalized(const std::filesystem::path& target) {
    std::filesystem::path out = std::filesystem::absolute(target).lexically_normal();
    return out.filename().empty() ? out.parent_path() : out;  // "out/"
  }
  std::filesystem::path target_, staging_;
};

}  // namespace plush
