#include "kernel/patch_orientation.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <queue>
#include <utility>

namespace whet {

namespace {

// Union-find over the faces of one patch.
std::int32_t find_root(std::vector<std::int32_t>& parent, std::int32_t x) {
  while (parent[static_cast<std::size_t>(x)] != x) {
    parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    x = parent[static_cast<std::size_t>(x)];
  }
  return x;
}

// One face side of a common edge: the edge's points in the face's traversal order.
struct SeamSide {
  std::uint64_t key;   // the undirected edge
  std::int32_t piece;  // global piece id
  PatchId patch;
  bool forward;        // traversed from the smaller point id to the larger
};

std::uint64_t undirected_key(PointId a, PointId b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

}  // namespace

std::vector<std::vector<signed char>> seam_consistent_face_signs(const PatchComplex& complex) {
  const PatchId np = complex.num_patches();
  std::vector<std::vector<signed char>> sign(static_cast<std::size_t>(np));
  std::vector<std::vector<std::int32_t>> piece_of(static_cast<std::size_t>(np));
  std::vector<std::size_t> piece_faces;  // faces per global piece
  std::vector<SeamSide> sides;
  for (PatchId i = 0; i < np; ++i) {
    const PatchMesh& m = complex.patch(i);
    const auto nf = static_cast<std::size_t>(m.faces_size());
    sign[static_cast<std::size_t>(i)].assign(nf, 1);
    std::vector<std::int32_t> parent(nf);
    std::iota(parent.begin(), parent.end(), 0);
    for (HalfedgeId h = 0; h < m.halfedges_size(); h += 2) {
      if (m.is_deleted_edge(PatchMesh::edge(h))) continue;
      const FaceId a = m.face(h), b = m.face(PatchMesh::opposite(h));
      if (a == kInvalid || b == kInvalid) continue;
      parent[static_cast<std::size_t>(find_root(parent, a))] = find_root(parent, b);
    }
    auto& piece = piece_of[static_cast<std::size_t>(i)];
    piece.assign(nf, -1);
    std::vector<std::int32_t> root_piece(nf, -1);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const auto r = static_cast<std::size_t>(find_root(parent, f));
      if (root_piece[r] < 0) {
        root_piece[r] = static_cast<std::int32_t>(piece_faces.size());
        piece_faces.push_back(0);
      }
      piece[static_cast<std::size_t>(f)] = root_piece[r];
      ++piece_faces[static_cast<std::size_t>(root_piece[r])];
    }
    // A common edge is a boundary edge of each patch holding it: record its face side.
    for (HalfedgeId h = 0; h < m.halfedges_size(); ++h) {
      if (m.is_deleted_edge(PatchMesh::edge(h))) continue;
      const FaceId f = m.face(h);
      if (f == kInvalid || !m.is_boundary(PatchMesh::opposite(h))) continue;
      const PointId from = m.point(m.from_vertex(h)), to = m.point(m.to_vertex(h));
      sides.push_back({undirected_key(from, to), piece[static_cast<std::size_t>(f)], i, from < to});
    }
  }

  // Votes between pieces: +1 per seam edge where they agree, -1 where they disagree.
  std::sort(sides.begin(), sides.end(),
            [](const SeamSide& x, const SeamSide& y) { return x.key < y.key; });
  std::map<std::pair<std::int32_t, std::int32_t>, int> votes;
  for (std::size_t s = 0; s < sides.size();) {
    std::size_t e = s;
    while (e < sides.size() && sides[e].key == sides[s].key) ++e;
    if (e - s == 2 && sides[s].patch != sides[s + 1].patch) {
      const SeamSide& x = sides[s];
      const SeamSide& y = sides[s + 1];
      const int agree = x.forward != y.forward ? 1 : -1;  // opposite traversal: consistent
      votes[{std::min(x.piece, y.piece), std::max(x.piece, y.piece)}] += agree;
    }
    s = e;
  }
  std::vector<std::vector<std::pair<std::int32_t, int>>> graph(piece_faces.size());
  for (const auto& [pair, v] : votes) {
    if (v == 0 || pair.first == pair.second) continue;
    const int rel = v > 0 ? 1 : -1;
    graph[static_cast<std::size_t>(pair.first)].push_back({pair.second, rel});
    graph[static_cast<std::size_t>(pair.second)].push_back({pair.first, rel});
  }

  // Breadth-first from the largest unvisited piece of each group.
  std::vector<std::int32_t> order(piece_faces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return piece_faces[static_cast<std::size_t>(a)] > piece_faces[static_cast<std::size_t>(b)];
  });
  std::vector<signed char> piece_sign(piece_faces.size(), 0);
  std::queue<std::int32_t> queue;
  for (const std::int32_t root : order) {
    if (piece_sign[static_cast<std::size_t>(root)] != 0) continue;
    piece_sign[static_cast<std::size_t>(root)] = 1;
    queue.push(root);
    while (!queue.empty()) {
      const std::int32_t p = queue.front();
      queue.pop();
      for (const auto& [q, rel] : graph[static_cast<std::size_t>(p)]) {
        if (piece_sign[static_cast<std::size_t>(q)] != 0) continue;
        piece_sign[static_cast<std::size_t>(q)] =
            static_cast<signed char>(rel * piece_sign[static_cast<std::size_t>(p)]);
        queue.push(q);
      }
    }
  }
  for (PatchId i = 0; i < np; ++i) {
    const auto& piece = piece_of[static_cast<std::size_t>(i)];
    auto& out = sign[static_cast<std::size_t>(i)];
    for (std::size_t f = 0; f < out.size(); ++f)
      if (piece[f] >= 0) out[f] = piece_sign[static_cast<std::size_t>(piece[f])];
  }
  return sign;
}

}  // namespace whet
