#include "util/ShippedFiles.h"

#include <filesystem>
#include <system_error>

namespace plush {

std::string shippedFile(const std::string& installed, const std::string& built) {
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::path program = fs::read_symlink("/proc/self/exe", error);
  if (error) return built;
  // <prefix>/bin/program -> <prefix>/installed
  const fs::path candidate = program.parent_path().parent_path() / installed;
  return fs::exists(candidate, error) ? candidate.string() : built;
}

}  // namespace plush
