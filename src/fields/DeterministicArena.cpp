#include "fields/DeterministicArena.h"

#include <sys/mman.h>

namespace plush {
namespace {
thread_local DeterministicArena* currentArena = nullptr;
constexpr std::size_t kAlignment = alignof(std::max_align_t);
std::size_t rounded(std::size_t bytes) { return (bytes + kAlignment - 1) / kAlignment * kAlignment; }
}  // namespace

DeterministicArena::DeterministicArena(std::size_t capacity) : capacity_(rounded(capacity)) {
  // Address space only: pages are committed when first touched.
  void* p = mmap(nullptr, capacity_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  base_ = static_cast<char*>(p);
}

DeterministicArena::~DeterministicArena() { munmap(base_, capacity_); }

void* DeterministicArena::allocate(std::size_t bytes) {
  const std::size_t size = rounded(bytes == 0 ? 1 : bytes);
  auto it = free_.find(size);
  if (it != free_.end() && !it->second.empty()) {
    void* p = it->second.back();
    it->second.pop_back();
    return p;
  }
  if (capacity_ - used_ < size) throw std::bad_alloc();
  void* p = base_ + used_;
  used_ += size;
  return p;
}

void DeterministicArena::deallocate(void* p, std::size_t bytes) {
  free_[rounded(bytes == 0 ? 1 : bytes)].push_back(p);
}

bool DeterministicArena::owns(const void* p) const {
  const char* c = static_cast<const char*>(p);
  return c >= base_ && c < base_ + capacity_;
}

DeterministicArena* DeterministicArena::current() { return currentArena; }

DeterministicArena::Scope::Scope(DeterministicArena& arena) : previous_(currentArena) { currentArena = &arena; }
DeterministicArena::Scope::~Scope() { currentArena = previous_; }

}  // namespace plush
