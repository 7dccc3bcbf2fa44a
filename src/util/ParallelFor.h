// body(i) for every i in [0, count), spread over `threads` (the calling
// thread takes a share). Each thread takes the next index not yet taken, so
// a few long items do not leave a thread idle while the other works through
// a strided share; callers put their longest items first. Results are
// written by index, so they do not depend on the number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace plush {

template <class Body>
void parallelFor(int count, int threads, Body&& body) {
  const int used = std::max(1, std::min(threads, count));
  if (used == 1) {
    for (int i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int i = next++; i < count; i = next++) body(i);
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < used; ++t) helpers.emplace_back(work);
  work();
  for (auto& h : helpers) h.join();
}

}  // namespace plush
