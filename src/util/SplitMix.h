// SplitMix64: a small random generator whose numbers are the same on every
// machine (the standard library's distributions are not), for generated toys
// and the points sampled on them.
#pragma once

#include <cstdint>

namespace plush {

class SplitMix {
 public:
  explicit SplitMix(std::uint64_t seed) : state_(0x9e3779b97f4a7c15ull * (seed + 1ull)) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t state_;
};

}  // namespace plush
