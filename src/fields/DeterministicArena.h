// A memory arena whose addresses are a function of the sequence of calls.
//
// CGAL's mean curvature flow keeps mesh elements in std::set ordered by
// address, so with the process heap its result depends on whatever was
// allocated before. Served from one contiguous block, element addresses keep
// the same relative order on every run, and so does the skeleton.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <new>
#include <vector>

namespace plush {

class DeterministicArena {
 public:
  /// Reserves `capacity` bytes of address space (committed as used).
  explicit DeterministicArena(std::size_t capacity);
  ~DeterministicArena();
  DeterministicArena(const DeterministicArena&) = delete;
  DeterministicArena& operator=(const DeterministicArena&) = delete;

  /// Freed blocks are reused last-in first-out per size; throws std::bad_alloc when full.
  void* allocate(std::size_t bytes);
  void deallocate(void* p, std::size_t bytes);
  bool owns(const void* p) const;

  /// The arena that allocations of this thread go to, or nullptr.
  static DeterministicArena* current();

  /// Makes `arena` current for this thread for the scope's lifetime.
  class Scope {
   public:
    explicit Scope(DeterministicArena& arena);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    DeterministicArena* previous_;
  };

 private:
  char* base_ = nullptr;
  std::size_t capacity_ = 0;
  std::size_t used_ = 0;
  std::map<std::size_t, std::vector<void*>> free_;
};

/// A std-style allocator drawing from the current arena (or the heap when
/// none is current, e.g. for objects made outside the arena's scope).
template <class T>
struct ArenaAllocator {
  using value_type = T;
  using pointer = T*;
  using const_pointer = const T*;
  using reference = T&;
  using const_reference = const T&;
  using size_type = std::size_t;
  using difference_type = std::ptrdiff_t;
  template <class U>
  struct rebind {
    using other = std::allocator<U>;
  };

  T* allocate(std::size_t n) {
    DeterministicArena* arena = DeterministicArena::current();
    const std::size_t bytes = n * sizeof(T);
    return static_cast<T*>(arena ? arena->allocate(bytes) : ::operator new(bytes));
  }
  void deallocate(T* p, std::size_t n) {
    DeterministicArena* arena = DeterministicArena::current();
    if (arena && arena->owns(p))
      arena->deallocate(p, n * sizeof(T));
    else
      ::operator delete(p);
  }
  // CGAL's In_place_list still calls the pre-C++20 members.
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  void destroy(U* p) {
    p->~U();
  }
  std::size_t max_size() const { return std::size_t(-1) / sizeof(T); }
};

template <class T, class U>
bool operator==(const ArenaAllocator<T>&, const ArenaAllocator<U>&) { return true; }
template <class T, class U>
bool operator!=(const ArenaAllocator<T>&, const ArenaAllocator<U>&) { return false; }

}  // namespace plush
