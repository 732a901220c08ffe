#pragma once
// A combinatorial check of a triangle soup for the sampler tests (marching cubes, surface
// nets), independent of the kernel's own builder and validate().
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "kernel/mesh_soup.h"

namespace whet::test {

// Combinatorial check of a closed oriented two-manifold soup, independent of the kernel:
// every directed edge once with its opposite once, every vertex link a single cycle.
struct SurfaceCheck {
  bool closed_manifold = true;
  bool balanced = true;  // every directed edge used as often as its opposite
  int euler = 0;
  int components = 0;
  std::string problem;
};

inline SurfaceCheck check_surface(const MeshSoup& s) {
  SurfaceCheck r;
  std::map<std::pair<int, int>, int> directed;
  std::vector<std::vector<std::pair<int, int>>> link(s.positions.size());
  std::set<int> used;
  for (const Tri& t : s.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      r.closed_manifold = false;
      r.problem = "repeated vertex in a triangle";
    }
    for (int c = 0; c < 3; ++c) {
      const int a = t[std::size_t(c)], b = t[std::size_t((c + 1) % 3)], o = t[std::size_t((c + 2) % 3)];
      ++directed[{a, b}];
      link[std::size_t(o)].push_back({a, b});
      used.insert(a);
    }
  }
  std::size_t undirected = 0;
  for (const auto& [e, n] : directed) {
    const auto it = directed.find({e.second, e.first});
    const int back = it == directed.end() ? 0 : it->second;
    if (n != back) r.balanced = false;
    if (n != 1 || back != 1) {
      r.closed_manifold = false;
      r.problem = "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " not matched";
    }
    if (e.first < e.second || it == directed.end()) ++undirected;
  }
  for (int v : used) {
    std::map<int, int> next;
    for (auto [a, b] : link[std::size_t(v)]) next[a] = b;
    if (next.size() != link[std::size_t(v)].size()) {
      r.closed_manifold = false;
      r.problem = "vertex " + std::to_string(v) + " link not simple";
      continue;
    }
    int steps = 0, x = next.begin()->first;
    do {
      auto it = next.find(x);
      if (it == next.end()) break;
      x = it->second;
      ++steps;
    } while (x != next.begin()->first && steps <= int(next.size()));
    if (steps != int(next.size())) {
      r.closed_manifold = false;
      r.problem = "vertex " + std::to_string(v) + " is not a single disk";
    }
  }
  r.euler = int(used.size()) - int(undirected) + int(s.triangles.size());
  std::vector<int> parent(s.positions.size());
  for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = int(i);
  std::function<int(int)> find = [&](int x) {
    return parent[std::size_t(x)] == x ? x : parent[std::size_t(x)] = find(parent[std::size_t(x)]);
  };
  for (const Tri& t : s.triangles) {
    parent[std::size_t(find(t[0]))] = find(t[1]);
    parent[std::size_t(find(t[1]))] = find(t[2]);
  }
  std::set<int> roots;
  for (int v : used) roots.insert(find(v));
  r.components = int(roots.size());
  return r;
}

}  // namespace whet::test
