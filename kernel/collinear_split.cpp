#include "kernel/collinear_split.h"

#include <unordered_map>

namespace whet {

namespace {

std::uint64_t undirected_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

bool collinear_distinct(const std::vector<Vec3>& p, const Tri& f) {
  if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) return false;
  return (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]).squaredNorm() == 0.0;
}

}  // namespace

bool has_collinear_triangles(const std::vector<Vec3>& positions, const std::vector<Tri>& tris) {
  for (const Tri& f : tris)
    if (collinear_distinct(positions, f)) return true;
  return false;
}

std::size_t split_collinear_triangles(const std::vector<Vec3>& positions, std::vector<Tri>& tris,
                                      std::vector<std::int32_t>& labels, int max_passes) {
  const bool labelled = !labels.empty();
  std::size_t removed = 0;
  for (int pass = 0; pass < max_passes; ++pass) {
    if (!has_collinear_triangles(positions, tris)) break;
    std::unordered_map<std::uint64_t, std::vector<std::int32_t>> edge_tris;
    edge_tris.reserve(tris.size() * 2);
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int k = 0; k < 3; ++k)
        if (tris[t][k] != tris[t][(k + 1) % 3])
          edge_tris[undirected_key(tris[t][k], tris[t][(k + 1) % 3])].push_back(static_cast<std::int32_t>(t));
    std::vector<char> touched(tris.size(), 0);  // removed or split in this pass
    std::vector<Tri> added;
    std::vector<std::int32_t> added_labels;
    std::size_t removed_now = 0;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const Tri& f = tris[t];
      if (touched[t] || !collinear_distinct(positions, f)) continue;
      // the long edge (a, b) and the middle corner c (between them: the points are collinear)
      int k = 0;
      double longest = -1.0;
      for (int i = 0; i < 3; ++i) {
        const double l = (positions[f[(i + 1) % 3]] - positions[f[i]]).squaredNorm();
        if (l > longest) longest = l, k = i;
      }
      const std::int32_t a = f[k], b = f[(k + 1) % 3], c = f[(k + 2) % 3];
      auto others = [&](std::int32_t u, std::int32_t v) {
        std::vector<std::int32_t> out;
        for (const std::int32_t s : edge_tris[undirected_key(u, v)])
          if (static_cast<std::size_t>(s) != t) out.push_back(s);
        return out;
      };
      const std::vector<std::int32_t> on_long = others(a, b);
      if (on_long.empty() || others(b, c).empty() || others(c, a).empty()) continue;  // dropping leaves no slit
      // a triangle on the long edge that is collinear too would split into collinear
      // halves: it goes first (its own long edge), this one at the next pass
      bool free = true;
      for (const std::int32_t s : on_long)
        free = free && !touched[std::size_t(s)] && !collinear_distinct(positions, tris[std::size_t(s)]);
      if (!free) continue;
      for (const std::int32_t s : on_long) {
        const Tri& g = tris[std::size_t(s)];
        int m = 0;
        while (!((g[m] == a && g[(m + 1) % 3] == b) || (g[m] == b && g[(m + 1) % 3] == a))) ++m;
        const std::int32_t u = g[m], v = g[(m + 1) % 3], j = g[(m + 2) % 3];
        added.push_back(Tri{u, c, j});
        added.push_back(Tri{c, v, j});
        if (labelled) added_labels.insert(added_labels.end(), 2, labels[std::size_t(s)]);
        touched[std::size_t(s)] = 1;
      }
      touched[t] = 1;
      ++removed_now;
    }
    if (removed_now == 0) break;
    removed += removed_now;
    std::size_t w = 0;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      if (touched[t]) continue;
      tris[w] = tris[t];
      if (labelled) labels[w] = labels[t];
      ++w;
    }
    tris.resize(w);
    tris.insert(tris.end(), added.begin(), added.end());
    if (labelled) {
      labels.resize(w);
      labels.insert(labels.end(), added_labels.begin(), added_labels.end());
    }
  }
  return removed;
}

}  // namespace whet
