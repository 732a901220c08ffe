// Counts deciding the final steps' retry. See recover/shared_point_retry.h.
#include "recover/shared_point_retry.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>

#include "kernel/bvh.h"
#include "kernel/errors.h"
#include "kernel/quality_metrics.h"
#include "kernel/shared_point_crossings.h"

namespace whet {

CrossingCounts count_crossings(const PatchComplex& complex, bool with_self_intersections,
                               unsigned threads) {
  const MeshSoup soup = weld_exact(complex.to_soup());
  CrossingCounts c;
  c.shared_point = find_shared_contacts(soup, 10.0, threads).point_crossings.size();
  if (with_self_intersections) c.self_intersections = count_self_intersections(soup, threads);
  return c;
}

namespace {

// A triangle's nine coordinates (corner order), -0 read as +0 as weld_exact reads it.
std::array<double, 9> key_of(const MeshSoup& soup, const Tri& t) {
  std::array<double, 9> k;
  for (int c = 0; c < 3; ++c)
    for (int d = 0; d < 3; ++d) {
      const double v = soup.positions[static_cast<std::size_t>(t[c])][d];
      k[static_cast<std::size_t>(3 * c + d)] = v == 0.0 ? 0.0 : v;
    }
  return k;
}

// (hash of the key, triangle), sorted: equal triangles are neighbours.
std::vector<std::pair<std::uint64_t, std::uint32_t>> sorted_hashes(const MeshSoup& soup) {
  std::vector<std::pair<std::uint64_t, std::uint32_t>> h(soup.triangles.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const std::array<double, 9> k = key_of(soup, soup.triangles[f]);
    std::uint64_t x = 0xcbf29ce484222325ull;
    for (double v : k) {
      std::uint64_t bits;
      std::memcpy(&bits, &v, sizeof bits);
      x = (x ^ bits) * 0x100000001b3ull;
      x ^= x >> 29;
    }
    h[f] = {x, static_cast<std::uint32_t>(f)};
  }
  std::sort(h.begin(), h.end());
  return h;
}

}  // namespace

std::pair<std::vector<char>, std::vector<char>> triangles_outside_common(const MeshSoup& a, const MeshSoup& b) {
  std::pair<std::vector<char>, std::vector<char>> out{std::vector<char>(a.triangles.size(), 1),
                                                       std::vector<char>(b.triangles.size(), 1)};
  const auto ha = sorted_hashes(a), hb = sorted_hashes(b);
  std::size_t i = 0, j = 0;
  while (i < ha.size() && j < hb.size()) {
    if (ha[i].first < hb[j].first) { ++i; continue; }
    if (hb[j].first < ha[i].first) { ++j; continue; }
    // One hash on both sides: pair the exactly equal triangles (a hash collision of two
    // different triangles pairs nothing).
    const std::uint64_t x = ha[i].first;
    std::size_t ie = i, je = j;
    while (ie < ha.size() && ha[ie].first == x) ++ie;
    while (je < hb.size() && hb[je].first == x) ++je;
    for (std::size_t p = i; p < ie; ++p) {
      const auto ka = key_of(a, a.triangles[ha[p].second]);
      for (std::size_t q = j; q < je; ++q)
        if (out.second[hb[q].second] && key_of(b, b.triangles[hb[q].second]) == ka) {
          out.first[ha[p].second] = 0;
          out.second[hb[q].second] = 0;
          break;
        }
    }
    i = ie;
    j = je;
  }
  return out;
}

CrossingCounts count_crossings_near(const MeshSoup& soup, const std::vector<char>& marked,
                                    bool with_self_intersections, unsigned threads) {
  const std::size_t n = soup.triangles.size();
  if (marked.size() != n)
    throw InvalidInput("count_crossings_near: " + std::to_string(marked.size()) + " flags for " +
                       std::to_string(n) + " triangles");
  CrossingCounts c;
  const auto box_of = [&](const Tri& t) {
    Aabb b;
    for (int k = 0; k < 3; ++k) b.extend(soup.positions[static_cast<std::size_t>(t[k])]);
    return b;
  };
  std::vector<Aabb> boxes;
  for (std::size_t f = 0; f < n; ++f)
    if (marked[f]) boxes.push_back(box_of(soup.triangles[f]));
  if (boxes.empty()) return c;
  const AabbTree tree(std::move(boxes));
  // The sub-soup: marked triangles and every one whose closed box touches a marked box.
  MeshSoup sub;
  std::vector<char> sub_marked;
  std::vector<std::int32_t> point_map(soup.positions.size(), -1);
  for (std::size_t f = 0; f < n; ++f) {
    const Tri& t = soup.triangles[f];
    bool near = marked[f] != 0;
    if (!near) {
      const Aabb b = box_of(t);
      tree.for_each_overlap(b, [&](std::int32_t) { near = true; });
    }
    if (!near) continue;
    Tri s;
    for (int k = 0; k < 3; ++k) {
      std::int32_t& m = point_map[static_cast<std::size_t>(t[k])];
      if (m < 0) {
        m = static_cast<std::int32_t>(sub.positions.size());
        sub.positions.push_back(soup.positions[static_cast<std::size_t>(t[k])]);
      }
      s[k] = m;
    }
    sub.triangles.push_back(s);
    sub_marked.push_back(marked[f]);
  }
  const MeshSoup welded = weld_exact(sub);  // triangles kept in order
  const auto counted = [&](const std::pair<FaceId, FaceId>& p) {
    return sub_marked[static_cast<std::size_t>(p.first)] || sub_marked[static_cast<std::size_t>(p.second)];
  };
  for (const auto& p : find_shared_contacts(welded, 10.0, threads).point_crossings)
    if (counted(p)) ++c.shared_point;
  if (with_self_intersections) {
    std::vector<std::pair<FaceId, FaceId>> pairs;
    count_self_intersections(welded, threads, &pairs);
    for (const auto& p : pairs)
      if (counted(p)) ++c.self_intersections;
  }
  return c;
}

}  // namespace whet
