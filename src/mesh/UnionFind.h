// Disjoint sets over 0..n-1 with path halving: face components, corner
// fans, boundary loops.
#pragma once

#include <numeric>
#include <vector>

namespace plush {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

}  // namespace plush
