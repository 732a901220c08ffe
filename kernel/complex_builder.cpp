// PatchComplex::from_soup(): decomposition of an indexed triangle soup into two-manifold,
// consistently oriented patches (Eq. 7). Steps:
//   1. check the input (indices, labels, finite positions);
//   2. split the triangles on the long edge of a zero-area triangle of three distinct
//      collinear points when dropping it would open a slit (kernel/collinear_split.h),
//      then drop degenerate and duplicate triangles;
//   3. join triangles of the same label across edges that exactly two of them share with
//      opposite directions (edges with 3+ triangles of the label, or a disagreement in
//      orientation, are cuts);
//   4. split pinched vertices: a connected piece that meets a point in two or more fans
//      has the extra fans cut off, until every piece uses each point once;
//   5. merge the pieces of one label into as few patches as possible while each patch
//      still uses every point at most once, then build each patch's half-edges.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "kernel/collinear_split.h"
#include "kernel/errors.h"
#include "kernel/patch_complex.h"
#include "kernel/union_find.h"

namespace whet {

namespace {

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

struct TriKeyHash {
  std::size_t operator()(const Tri& t) const {
    std::uint64_t h = 1469598103934665603ull;
    for (auto v : t) h = (h ^ static_cast<std::uint32_t>(v)) * 1099511628211ull;
    return static_cast<std::size_t>(h);
  }
};

void check_input(const MeshSoup& soup) {
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (std::size_t i = 0; i < soup.positions.size(); ++i)
    if (!soup.positions[i].allFinite())
      throw InvalidInput("point " + std::to_string(i) + " has a non-finite coordinate");
  for (std::size_t t = 0; t < soup.triangles.size(); ++t)
    for (auto v : soup.triangles[t])
      if (v < 0 || v >= n)
        throw InvalidInput("triangle " + std::to_string(t) + " uses point " + std::to_string(v) +
                           ", outside 0.." + std::to_string(n - 1));
  if (soup.labelled()) {
    if (soup.triangle_patch.size() != soup.triangles.size())
      throw InvalidInput("triangle_patch has " + std::to_string(soup.triangle_patch.size()) +
                         " labels for " + std::to_string(soup.triangles.size()) + " triangles");
    for (std::size_t t = 0; t < soup.triangle_patch.size(); ++t) {
      const auto l = soup.triangle_patch[t];
      if (l < 0 || static_cast<std::size_t>(l) >= soup.patches.size())
        throw InvalidInput("triangle " + std::to_string(t) + " has patch label " +
                           std::to_string(l) + " but there are " +
                           std::to_string(soup.patches.size()) + " patches");
    }
  }
}

}  // namespace

// Builds complexes; a friend of PatchComplex so it can fill the private arrays.
class ComplexBuilder {
 public:
  static PatchComplex build(const MeshSoup& soup, BuildReport& report);
};

PatchComplex ComplexBuilder::build(const MeshSoup& soup, BuildReport& report) {
  check_input(soup);
  report = BuildReport{};
  report.input_triangles = soup.triangles.size();

  // ---- 2. keep non-degenerate, first-seen triangles ----
  std::vector<Tri> tris;
  std::vector<std::int32_t> labels;
  {
    // The soup is copied only when it has collinear triangles to split (rare: other
    // samplers' corners on grid nodes); otherwise its own arrays are read.
    std::vector<Tri> split_tris;
    std::vector<std::int32_t> split_labels;
    const std::vector<Tri>* tris_in = &soup.triangles;
    const std::vector<std::int32_t>* labels_in = &soup.triangle_patch;
    if (has_collinear_triangles(soup.positions, soup.triangles)) {
      split_tris = soup.triangles;
      split_labels = soup.triangle_patch;
      report.split_collinear = split_collinear_triangles(soup.positions, split_tris, split_labels);
      tris_in = &split_tris;
      labels_in = &split_labels;
    }
    const std::vector<Tri>& in_tris = *tris_in;
    const std::vector<std::int32_t>& in_labels = *labels_in;
    std::unordered_set<Tri, TriKeyHash> seen;
    for (std::size_t t = 0; t < in_tris.size(); ++t) {
      const Tri& f = in_tris[t];
      if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2]) {
        ++report.dropped_degenerate;
        continue;
      }
      const Vec3& a = soup.positions[f[0]];
      const Vec3& b = soup.positions[f[1]];
      const Vec3& c = soup.positions[f[2]];
      if ((b - a).cross(c - a).squaredNorm() == 0.0) {
        ++report.dropped_degenerate;
        continue;
      }
      Tri key = f;
      std::sort(key.begin(), key.end());
      if (!seen.insert(key).second) {
        ++report.dropped_duplicate;
        continue;
      }
      tris.push_back(f);
      labels.push_back(soup.labelled() ? in_labels[t] : 0);
    }
  }
  const auto nf = static_cast<std::int32_t>(tris.size());

  // ---- union statistics: non-manifold edges and vertices (before decomposition) ----
  std::unordered_map<std::uint64_t, std::vector<std::int32_t>> edge_faces;  // face*3+k
  edge_faces.reserve(static_cast<std::size_t>(nf) * 2);
  for (std::int32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) edge_faces[edge_key(tris[f][k], tris[f][(k + 1) % 3])].push_back(3 * f + k);
  for (const auto& [key, uses] : edge_faces)
    if (uses.size() >= 3) ++report.nonmanifold_edges;
  {
    // A point is non-manifold when its triangles form two or more edge-connected fans.
    UnionFind fans(static_cast<std::size_t>(nf) * 3);
    for (const auto& [key, uses] : edge_faces)
      for (std::size_t i = 1; i < uses.size(); ++i) {
        const std::int32_t f0 = uses[0] / 3, k0 = uses[0] % 3, f1 = uses[i] / 3, k1 = uses[i] % 3;
        // Unite corners at the same point across the shared edge.
        for (int a = 0; a < 2; ++a) {
          const std::int32_t p = tris[f0][(k0 + a) % 3];
          for (int b = 0; b < 2; ++b)
            if (tris[f1][(k1 + b) % 3] == p) fans.unite(3 * f0 + (k0 + a) % 3, 3 * f1 + (k1 + b) % 3);
        }
      }
    std::unordered_map<std::int32_t, std::int32_t> first_root;
    std::unordered_set<std::int32_t> bad;
    for (std::int32_t c = 0; c < 3 * nf; ++c) {
      const std::int32_t p = tris[c / 3][c % 3];
      const std::int32_t r = fans.find(c);
      auto [it, inserted] = first_root.emplace(p, r);
      if (!inserted && it->second != r) bad.insert(p);
    }
    report.nonmanifold_vertices = bad.size();
  }

  // ---- 3. joins: neighbour[3f+k] = 3g+l of the same label, consistently oriented ----
  std::vector<std::int32_t> neighbour(static_cast<std::size_t>(nf) * 3, kInvalid);
  for (const auto& [key, uses] : edge_faces) {
    // Uses of this edge grouped by label; a join needs exactly two uses in one label.
    for (std::size_t i = 0; i < uses.size(); ++i) {
      const std::int32_t li = labels[uses[i] / 3];
      std::int32_t same = 0, other = kInvalid;
      for (std::size_t j = 0; j < uses.size(); ++j) {
        if (labels[uses[j] / 3] != li) continue;
        ++same;
        if (j != i) other = uses[j];
      }
      // Without labels every triangle has label 0, so 3+ uses means a cut.
      if (same != 2) continue;
      const Tri& fi = tris[uses[i] / 3];
      const Tri& fo = tris[other / 3];
      const std::int32_t a = fi[uses[i] % 3];
      const std::int32_t oa = fo[other % 3];
      if (a == oa) {  // same direction: orientations disagree
        if (uses[i] < other) ++report.orientation_cuts;
        continue;
      }
      neighbour[uses[i]] = other;
    }
  }

  // ---- 4. pieces, split at pinched points until each piece uses a point once ----
  std::vector<std::int32_t> piece_of;
  std::vector<std::int32_t> corner_class;  // representative corner per corner
  for (;;) {
    UnionFind pieces(static_cast<std::size_t>(nf));
    UnionFind corners(static_cast<std::size_t>(nf) * 3);
    for (std::int32_t c = 0; c < 3 * nf; ++c) {
      const std::int32_t o = neighbour[c];
      if (o == kInvalid) continue;
      const std::int32_t f = c / 3, k = c % 3, g = o / 3, l = o % 3;
      pieces.unite(f, g);
      // Edge k of f runs tris[f][k] -> tris[f][k+1]; edge l of g runs the other way.
      corners.unite(3 * f + k, 3 * g + (l + 1) % 3);
      corners.unite(3 * f + (k + 1) % 3, 3 * g + l);
    }
    piece_of.assign(nf, 0);
    corner_class.assign(static_cast<std::size_t>(nf) * 3, 0);
    for (std::int32_t f = 0; f < nf; ++f) piece_of[f] = pieces.find(f);
    for (std::int32_t c = 0; c < 3 * nf; ++c) corner_class[c] = corners.find(c);

    // Pinches: a (piece, point) met by two or more corner classes.
    std::unordered_map<std::uint64_t, std::int32_t> class_of_piece_point;
    std::unordered_set<std::int32_t> extra_fans;  // corner classes to cut off
    for (std::int32_t c = 0; c < 3 * nf; ++c) {
      const std::uint64_t key = (static_cast<std::uint64_t>(piece_of[c / 3]) << 32) |
                                static_cast<std::uint32_t>(tris[c / 3][c % 3]);
      auto [it, inserted] = class_of_piece_point.emplace(key, corner_class[c]);
      if (!inserted && it->second != corner_class[c]) extra_fans.insert(corner_class[c]);
    }
    if (extra_fans.empty()) break;
    // Cut every join between a face of an extra fan and a face outside it.
    std::vector<std::int32_t> fan_of_face(nf, kInvalid);
    for (std::int32_t c = 0; c < 3 * nf; ++c)
      if (extra_fans.count(corner_class[c])) fan_of_face[c / 3] = corner_class[c];
    bool cut_any = false;
    for (std::int32_t c = 0; c < 3 * nf; ++c) {
      const std::int32_t o = neighbour[c];
      if (o == kInvalid) continue;
      if (fan_of_face[c / 3] != fan_of_face[o / 3]) {
        neighbour[c] = kInvalid;
        neighbour[o] = kInvalid;
        cut_any = true;
      }
    }
    if (!cut_any) throw TopologyError("decomposition could not separate a pinched vertex");
  }

  // ---- 5. merge pieces of a label into patches with disjoint point sets ----
  std::vector<std::int32_t> piece_ids;
  std::unordered_map<std::int32_t, std::vector<std::int32_t>> faces_of_piece;
  for (std::int32_t f = 0; f < nf; ++f) {
    auto& list = faces_of_piece[piece_of[f]];
    if (list.empty()) piece_ids.push_back(piece_of[f]);
    list.push_back(f);
  }
  // Largest pieces first so the main piece of a label keeps the label's plain name;
  // ties by first face for determinism.
  std::stable_sort(piece_ids.begin(), piece_ids.end(), [&](std::int32_t a, std::int32_t b) {
    if (labels[a] != labels[b]) return labels[a] < labels[b];
    return faces_of_piece[a].size() > faces_of_piece[b].size();
  });

  PatchComplex complex;
  complex.positions_ = soup.positions;
  complex.users_.assign(soup.positions.size(), {});

  struct Draft {
    std::int32_t label;
    std::unordered_set<std::int32_t> points;
    std::vector<std::int32_t> pieces;
  };
  std::vector<Draft> drafts;
  std::vector<int> drafts_of_label_count;
  for (std::int32_t piece : piece_ids) {
    const std::int32_t label = labels[piece];
    std::unordered_set<std::int32_t> pts;
    for (std::int32_t f : faces_of_piece[piece])
      for (auto p : tris[f]) pts.insert(p);
    Draft* target = nullptr;
    for (auto& d : drafts) {
      if (d.label != label) continue;
      bool disjoint = true;
      for (auto p : pts)
        if (d.points.count(p)) {
          disjoint = false;
          break;
        }
      if (disjoint) {
        target = &d;
        break;
      }
    }
    if (!target) {
      drafts.push_back(Draft{label, {}, {}});
      target = &drafts.back();
    }
    target->points.insert(pts.begin(), pts.end());
    target->pieces.push_back(piece);
  }

  std::unordered_map<std::int32_t, int> label_uses;
  for (const auto& d : drafts) {
    PatchMesh mesh;
    const int n = ++label_uses[d.label];
    if (soup.labelled()) {
      const PatchInfo& info = soup.patches[d.label];
      mesh.name = n == 1 ? info.name : info.name + "#" + std::to_string(n);
      mesh.front_material = info.front_material;
      mesh.back_material = info.back_material;
    } else {
      mesh.name = n == 1 ? "surface" : "surface#" + std::to_string(n);
    }
    std::unordered_map<std::int32_t, VertexId> local;  // corner class -> local vertex
    std::vector<std::array<VertexId, 3>> faces;
    for (std::int32_t piece : d.pieces)
      for (std::int32_t f : faces_of_piece[piece]) {
        std::array<VertexId, 3> lf{};
        for (int k = 0; k < 3; ++k) {
          const std::int32_t cls = corner_class[3 * f + k];
          auto it = local.find(cls);
          if (it == local.end()) it = local.emplace(cls, mesh.add_vertex(tris[f][k])).first;
          lf[k] = it->second;
        }
        faces.push_back(lf);
      }
    mesh.build(faces);
    const auto pid = static_cast<PatchId>(complex.patches_.size());
    for (VertexId v = 0; v < mesh.vertices_size(); ++v)
      complex.users_[mesh.point(v)].push_back(VertexRef{pid, v});
    complex.patches_.push_back(std::move(mesh));
  }
  for (const auto& u : complex.users_)
    if (u.empty()) ++report.unused_points;
  return complex;
}

PatchComplex PatchComplex::from_soup(const MeshSoup& soup, BuildReport* report) {
  BuildReport local;
  PatchComplex c = ComplexBuilder::build(soup, report ? *report : local);
  return c;
}

}  // namespace whet
