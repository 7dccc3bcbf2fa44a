// body(i) for every i in [0, count), spread over `threads` (the calling
// thread takes a share): thread t does i = t, t + threads, ... Results are
// written by index, so they do not depend on the number of threads.
#pragma once

#include <algorithm>
#include <thread>
#include <vector>

namespace plush {

template <class Body>
void parallelFor(int count, int threads, Body&& body) {
  const int used = std::max(1, std::min(threads, count));
  auto work = [&](int first) {
    for (int i = first; i < count; i += used) body(i);
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < used; ++t) helpers.emplace_back(work, t);
  work(0);
  for (auto& h : helpers) h.join();
}

}  // namespace plush
