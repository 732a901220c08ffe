#pragma once
// Disjoint sets over 0..n-1 with path halving. The root of a set is its smallest element,
// so results are deterministic whatever the order of unions.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace whet {

struct UnionFind {
  std::vector<std::int32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  /// The representative (smallest element) of x's set.
  std::int32_t find(std::int32_t x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      const auto up = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      parent[static_cast<std::size_t>(x)] = up;
      x = up;
    }
    return x;
  }
  void unite(std::int32_t a, std::int32_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

}  // namespace whet
