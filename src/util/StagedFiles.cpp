#include "util/StagedFiles.h"

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <mutex>
#include <fstream>
#include <regex>
#include <signal.h>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace fs = std::filesystem;

namespace plush {
namespace {

const char* kMarker = ".partial-";

// Whether process `pid` still runs (kill with no signal only asks).
bool running(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

// The staged files a signal handler removes before the process ends: a
// fixed table, so that the handler touches no allocator and takes no lock
// (each slot is claimed, filled and freed through its atomic state).
struct Slot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 holds a staged file
  char path[PATH_MAX];
};
Slot slots[128];

void removeStagedAndDie(int signal) {
  for (Slot& slot : slots)
    if (slot.state.load() == 2) ::unlink(slot.path);
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

void installSignalHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction action {};
      struct sigaction before {};
      ::sigaction(signal, nullptr, &before);
      if (before.sa_handler == SIG_IGN) continue;  // nohup: keep ignoring it
      action.sa_handler = removeStagedAndDie;
      sigemptyset(&action.sa_mask);
      ::sigaction(signal, &action, nullptr);
    }
  });
}

int claimSlot(const fs::path& path) {
  const std::string text = path.string();
  if (text.size() >= PATH_MAX) return -1;
  for (int k = 0; k < static_cast<int>(std::size(slots)); ++k) {
    int free = 0;
    if (!slots[k].state.compare_exchange_strong(free, 1)) continue;
    std::memcpy(slots[k].path, text.c_str(), text.size() + 1);
    slots[k].state.store(2);
    return k;
  }
  return -1;  // the next run removes it if a signal comes
}

void freeSlot(int slot) {
  if (slot >= 0) slots[slot].state.store(0);
}

fs::path normalized(const fs::path& target) {
  fs::path out = fs::absolute(target).lexically_normal();
  return out.filename().empty() ? out.parent_path() : out;  // "out/"
}

}  // namespace

fs::path stagingName(const fs::path& target) {
  static std::atomic<unsigned long> next{0};
  const fs::path whole = normalized(target);
  return whole.parent_path() / ("." + whole.filename().string() + kMarker + std::to_string(::getpid()) + "-" +
                                std::to_string(next++));
}

void removeStaleStaging(const fs::path& directory) {
  static const std::regex staged(R"(\..*\.partial-([0-9]+)-[0-9]+)");
  std::error_code error;
  for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error)) {
    std::smatch m;
    const std::string name = it->path().filename().string();
    if (!std::regex_match(name, m, staged) || running(std::stol(m[1].str()))) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

StagedFiles::~StagedFiles() {
  std::error_code ignored;
  for (const Staged& s : staged_) {
    fs::remove(s.temporary, ignored);
    freeSlot(s.slot);
  }
}

fs::path StagedFiles::stage(const fs::path& target) {
  installSignalHandlers();
  const fs::path directory = normalized(target).parent_path();
  fs::create_directories(directory);
  removeStaleStaging(directory);
  const fs::path temporary = stagingName(target);
  staged_.push_back({temporary, target, claimSlot(temporary)});
  return temporary;
}

void StagedFiles::write(const fs::path& target, const std::string& bytes) {
  const fs::path temporary = stage(target);
  std::ofstream out(temporary, std::ios::binary);
  out << bytes;
  out.close();
  if (!out) throw std::runtime_error(target.string() + ": cannot write (" + std::strerror(errno) + ")");
}

void StagedFiles::commit() {
  for (const Staged& s : staged_) {
    fs::rename(s.temporary, s.target);
    freeSlot(s.slot);
  }
  staged_.clear();
}

StagingDirectory::StagingDirectory(const fs::path& target) : target_(normalized(target)) {
  fs::create_directories(target_.parent_path());
  removeStaleStaging(target_.parent_path());
  staging_ = stagingName(target_);
  fs::create_directories(staging_);
}

StagingDirectory::~StagingDirectory() {
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagingDirectory::commit() {
  fs::create_directories(target_);
  for (const auto& entry : fs::directory_iterator(staging_)) {
    const fs::path destination = target_ / entry.path().filename();
    if (fs::is_directory(destination)) fs::remove_all(destination);
    fs::rename(entry.path(), destination);
  }
}

}  // namespace plush
