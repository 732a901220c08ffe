// Surface nets for a scalar field and for material labels. See kernel/surface_nets.h and
// docs/sampling.md ("Surface nets").
//
// Both extractors run one dual scheme over a padded grid of labels (the scalar field's
// labels are inside = 1, outside = 0):
//   1. Every cell with two labels or more: its crossed edges (labels differ at the two
//      ends) are grouped by the face segments of marching cubes (a face with 2 crossings
//      links them; an ambiguous face A B / B A links the pairs cutting off the corners of
//      the label that is not connected; a face with 3-4 labels links all its crossings,
//      as the face junction point of multi-material marching cubes does). Each group (a
//      connected component = one marching-cubes patch of the cell) gets one vertex at the
//      mean of its crossing points.
//   2. Every crossed edge gives a quad of the four component vertices around it (one per
//      cell), oriented with its normal from the higher label into the lower one, split
//      along the shorter diagonal.
// The output is the dual of the marching-cubes / multi-material marching-cubes complex
// (same face decisions), hence closed per label; where two cells would be joined twice
// through one face (a tube thinner than a cell) each face segment gets its own vertex, so
// two-label output is always two-manifold (resolve_doubled_links).
#include "kernel/surface_nets.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "kernel/cell_relaxation.h"
#include "kernel/errors.h"

namespace whet {
namespace {

// Face corner lists in cyclic order (corner c = x + 2y + 4z), and the face's normal axis.
constexpr int kFaceCorners[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                    {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
constexpr int kFaceAxis[6] = {0, 0, 1, 1, 2, 2};

// Local edge id of the cube edge along `axis` whose lower corner is `corner` (bit `axis`
// clear): 4 * axis + du + 2 dw with u = axis + 1, w = axis + 2 (mod 3).
int local_edge(int corner, int axis) {
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  return 4 * axis + ((corner >> u) & 1) + 2 * ((corner >> w) & 1);
}
int edge_lower_corner(int e) {
  const int axis = e / 4, u = (axis + 1) % 3, w = (axis + 2) % 3;
  return ((e & 1) << u) | (((e >> 1) & 1) << w);
}

using Node = std::array<int, 3>;

/// What the dual scheme needs from its input, in padded node coordinates.
class LabelSource {
 public:
  virtual ~LabelSource() = default;
  virtual std::int32_t label(int I, int J, int K) const = 0;
  /// Crossing point of the edge from node n along +axis (its labels differ).
  virtual Vec3 crossing(const Node& n, int axis) const = 0;
  /// Ambiguous face with label x on one diagonal and y on the other (corners `c` in
  /// cyclic order): true when x is connected across the face. Must depend on the face
  /// only (both cells of the face ask).
  virtual bool connects(std::int32_t x, std::int32_t y, const std::array<Node, 4>& c) const = 0;
};

class DualExtractor {
 public:
  DualExtractor(const LabelSource& src, std::array<int, 3> pdims, SurfaceNetsReport& rep)
      : src_(src), pd_(pdims), rep_(rep) {}

  /// Runs both passes; `patch_of` maps a label pair (a < b) to a patch index.
  template <class PatchOf>
  MeshSoup run(PatchOf&& patch_of) {
    for (int K = 0; K + 1 < pd_[2]; ++K)
      for (int J = 0; J + 1 < pd_[1]; ++J)
        for (int I = 0; I + 1 < pd_[0]; ++I) cell(I, J, K);
    resolve_doubled_links();
    for (std::size_t r = 0; r < cells_.size(); ++r) quads_of(r, patch_of);
    rep_.vertices = out_.positions.size();
    rep_.active_cells = cells_.size();
    rep_.triangles = out_.triangles.size();
    return std::move(out_);
  }

 private:
  struct CellRecord {
    std::uint64_t key;
    std::array<std::int32_t, 12> vertex;  // per local edge, -1 when not crossed
  };

  std::uint64_t pindex(int I, int J, int K) const {
    return std::uint64_t(I) + std::uint64_t(pd_[0]) * (std::uint64_t(J) + std::uint64_t(pd_[1]) * std::uint64_t(K));
  }

  const Vec3& crossing(const Node& n, int axis) {
    const std::uint64_t key = pindex(n[0], n[1], n[2]) * 3 + std::uint64_t(axis);
    auto it = crossings_.find(key);
    if (it == crossings_.end()) {
      it = crossings_.emplace(key, src_.crossing(n, axis)).first;
      ++rep_.crossed_edges;
    }
    return it->second;
  }

  void cell(int I, int J, int K) {
    std::array<std::int32_t, 8> lab;
    bool uniform = true;
    for (int c = 0; c < 8; ++c) {
      lab[std::size_t(c)] = src_.label(I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1));
      uniform = uniform && lab[std::size_t(c)] == lab[0];
    }
    if (uniform) return;
    std::array<int, 12> parent;
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      return x;
    };
    auto unite = [&](int a, int b) { parent[std::size_t(find(a))] = find(b); };
    std::array<bool, 12> crossed{};
    for (int e = 0; e < 12; ++e) {
      const int c0 = edge_lower_corner(e), c1 = c0 | (1 << (e / 4));
      crossed[std::size_t(e)] = lab[std::size_t(c0)] != lab[std::size_t(c1)];
    }
    // Faces whose two segments must be checked for a doubled link once the groups are known.
    struct TwoSegments {
      std::uint64_t face_key;
      std::array<std::array<int, 2>, 2> seg;  // the local edges each segment joins
    };
    std::array<TwoSegments, 6> two_seg;
    int n_two_seg = 0;
    for (int f = 0; f < 6; ++f) {
      std::array<std::int32_t, 4> l;
      std::array<Node, 4> node;
      std::array<int, 4> fe;  // local edge between face corners m and m+1
      std::array<bool, 4> bi;
      int nb = 0;
      for (int m = 0; m < 4; ++m) {
        const int c = kFaceCorners[f][m];
        l[std::size_t(m)] = lab[std::size_t(c)];
        node[std::size_t(m)] = {I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1)};
      }
      for (int m = 0; m < 4; ++m) {
        const int a = kFaceCorners[f][m], b = kFaceCorners[f][(m + 1) % 4];
        const int lo = std::min(a, b), axis = std::countr_zero(unsigned(a ^ b));
        fe[std::size_t(m)] = local_edge(lo, axis);
        bi[std::size_t(m)] = l[std::size_t(m)] != l[std::size_t((m + 1) % 4)];
        nb += bi[std::size_t(m)] ? 1 : 0;
      }
      if (nb == 0) continue;
      if (nb == 2) {
        int first = -1;
        for (int m = 0; m < 4; ++m)
          if (bi[std::size_t(m)]) {
            if (first < 0) first = fe[std::size_t(m)];
            else unite(first, fe[std::size_t(m)]);
          }
        continue;
      }
      if (nb == 4 && (l[0] == l[2] || l[1] == l[3])) {
        bool even_connected;  // corners 0 and 2 connected: segments cut off corners 1 and 3
        if (l[0] == l[2] && l[1] == l[3]) {
          even_connected = src_.connects(l[0], l[1], node);
          const std::uint64_t key = face_key(node, kFaceAxis[f]);
          if (ambiguous_faces_.insert(key).second) ++rep_.ambiguous_faces;
        } else {
          even_connected = l[0] == l[2];
        }
        TwoSegments ts{face_key(node, kFaceAxis[f]), {}};
        if (even_connected)  // corner 1 between face edges 0, 1; corner 3 between 2, 3
          ts.seg = {{{fe[0], fe[1]}, {fe[2], fe[3]}}};
        else  // corner 0 between face edges 3, 0; corner 2 between 1, 2
          ts.seg = {{{fe[3], fe[0]}, {fe[1], fe[2]}}};
        for (const auto& g : ts.seg) unite(g[0], g[1]);
        two_seg[std::size_t(n_two_seg++)] = ts;
        continue;
      }
      // Three or four labels on the face: all its crossings meet at a junction.
      int first = -1;
      for (int m = 0; m < 4; ++m)
        if (bi[std::size_t(m)]) {
          if (first < 0) first = fe[std::size_t(m)];
          else unite(first, fe[std::size_t(m)]);
        }
    }
    for (int s = 0; s < n_two_seg; ++s) {
      const TwoSegments& ts = two_seg[std::size_t(s)];
      auto [it, inserted] = two_segment_faces_.emplace(ts.face_key, FaceSegments{});
      if (inserted)
        for (int g = 0; g < 2; ++g)
          for (int x = 0; x < 2; ++x) it->second.seg[std::size_t(g)][std::size_t(x)] = global_edge(I, J, K, ts.seg[std::size_t(g)][std::size_t(x)]);
      if (find(ts.seg[0][0]) == find(ts.seg[1][0])) ++it->second.same;
    }

    // One vertex per group, at the mean of its crossing points.
    CellRecord rec{pindex(I, J, K), {}};
    rec.vertex.fill(-1);
    std::array<std::int32_t, 12> root_vertex;
    root_vertex.fill(-1);
    int groups = 0;
    for (int e = 0; e < 12; ++e) {
      if (!crossed[std::size_t(e)]) continue;
      const int r = find(e);
      if (root_vertex[std::size_t(r)] >= 0) continue;
      Vec3 sum = Vec3::Zero();
      int n = 0;
      std::vector<std::int32_t> labels_here;
      for (int g = 0; g < 12; ++g) {
        if (!crossed[std::size_t(g)] || find(g) != r) continue;
        const int c0 = edge_lower_corner(g), axis = g / 4;
        sum += crossing(Node{I + (c0 & 1), J + ((c0 >> 1) & 1), K + ((c0 >> 2) & 1)}, axis);
        ++n;
        for (int c : {c0, c0 | (1 << axis)})
          if (std::find(labels_here.begin(), labels_here.end(), lab[std::size_t(c)]) == labels_here.end())
            labels_here.push_back(lab[std::size_t(c)]);
      }
      if (labels_here.size() >= 3) ++rep_.junction_cells;
      root_vertex[std::size_t(r)] = static_cast<std::int32_t>(out_.positions.size());
      out_.positions.push_back(sum / double(n));
      ++groups;
    }
    if (groups > 1) ++rep_.split_cells;
    for (int e = 0; e < 12; ++e)
      if (crossed[std::size_t(e)]) rec.vertex[std::size_t(e)] = root_vertex[std::size_t(find(e))];
    cell_index_.emplace(rec.key, cells_.size());
    cells_.push_back(rec);
  }

  // Global key (start node * 3 + axis, as crossings_) of local edge e of cell (I, J, K).
  std::uint64_t global_edge(int I, int J, int K, int e) const {
    const int c0 = edge_lower_corner(e);
    return pindex(I + (c0 & 1), J + ((c0 >> 1) & 1), K + ((c0 >> 2) & 1)) * 3 + std::uint64_t(e / 4);
  }

  // A face whose two segments are in one group in both its cells joins the same two
  // vertices twice (a tube thinner than a cell): each segment gets a vertex of its own at
  // the mean of its two crossings, inserted between the two cell vertices in the quads of
  // both crossings, so the dual edge splits in two and every edge keeps two faces.
  void resolve_doubled_links() {
    std::vector<std::uint64_t> keys;
    for (const auto& [key, info] : two_segment_faces_)
      if (info.same >= 2) keys.push_back(key);
    std::sort(keys.begin(), keys.end());  // deterministic vertex order
    for (std::uint64_t key : keys) {
      ++rep_.doubled_links;
      for (const auto& g : two_segment_faces_.at(key).seg) {
        const auto id = static_cast<std::int32_t>(out_.positions.size());
        out_.positions.push_back(0.5 * (crossings_.at(g[0]) + crossings_.at(g[1])));
        for (std::uint64_t e : g) split_vertex_.emplace(std::pair{key, e}, id);
      }
    }
  }

  std::uint64_t face_key(const std::array<Node, 4>& node, int axis) const {
    Node lo = node[0];
    for (const Node& n : node)
      for (int a = 0; a < 3; ++a) lo[std::size_t(a)] = std::min(lo[std::size_t(a)], n[std::size_t(a)]);
    return pindex(lo[0], lo[1], lo[2]) * 3 + std::uint64_t(axis);
  }

  // Quads of the crossed edges that start at the cell's lowest corner (each crossed edge
  // is the corner-0 edge of exactly one cell).
  template <class PatchOf>
  void quads_of(std::size_t r, PatchOf&& patch_of) {
    const CellRecord& rec = cells_[r];
    std::uint64_t n = rec.key;
    const int I = int(n % std::uint64_t(pd_[0]));
    n /= std::uint64_t(pd_[0]);
    const int J = int(n % std::uint64_t(pd_[1]));
    const int K = int(n / std::uint64_t(pd_[1]));
    for (int axis = 0; axis < 3; ++axis) {
      if (rec.vertex[std::size_t(4 * axis)] < 0) continue;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      // Cells around the edge, counter-clockwise about +axis.
      static constexpr int kAround[4][2] = {{-1, -1}, {0, -1}, {0, 0}, {-1, 0}};
      std::array<std::int32_t, 4> q{};
      std::array<Node, 4> cell{};
      bool complete = true;
      for (int m = 0; m < 4; ++m) {
        Node c{I, J, K};
        c[std::size_t(u)] += kAround[m][0];
        c[std::size_t(w)] += kAround[m][1];
        if (c[std::size_t(u)] < 0 || c[std::size_t(w)] < 0) {
          complete = false;
          break;
        }
        auto it = cell_index_.find(pindex(c[0], c[1], c[2]));
        if (it == cell_index_.end()) {
          complete = false;
          break;
        }
        const int corner = ((-kAround[m][0]) << u) | ((-kAround[m][1]) << w);
        q[std::size_t(m)] = cells_[it->second].vertex[std::size_t(local_edge(corner, axis))];
        cell[std::size_t(m)] = c;
      }
      if (!complete) continue;  // the grid's border without close_at_border: open there
      Node far{I, J, K};
      far[std::size_t(axis)] += 1;
      const std::int32_t la = src_.label(I, J, K), lb = src_.label(far[0], far[1], far[2]);
      const std::int32_t patch = patch_of(std::min(la, lb), std::max(la, lb));
      if (!split_vertex_.empty()) {
        // Sides through a doubled face get that segment's vertex (resolve_doubled_links).
        std::vector<std::int32_t> poly;
        std::size_t fan = 0;
        const std::uint64_t edge = pindex(I, J, K) * 3 + std::uint64_t(axis);
        for (int m = 0; m < 4; ++m) {
          poly.push_back(q[std::size_t(m)]);
          const Node& a = cell[std::size_t(m)];
          const Node& b = cell[std::size_t((m + 1) % 4)];
          int d = 0;
          while (a[std::size_t(d)] == b[std::size_t(d)]) ++d;
          Node lo = a;
          lo[std::size_t(d)] = std::max(a[std::size_t(d)], b[std::size_t(d)]);
          auto it = split_vertex_.find(std::pair{pindex(lo[0], lo[1], lo[2]) * 3 + std::uint64_t(d), edge});
          if (it != split_vertex_.end()) {
            fan = poly.size();
            poly.push_back(it->second);
          }
        }
        if (poly.size() > 4) {
          if (la < lb) std::reverse(poly.begin(), poly.end()), fan = poly.size() - 1 - fan;
          // Fan from the inserted vertex (its two dual edges then have two faces each).
          const std::size_t n = poly.size();
          for (std::size_t k = 1; k + 1 < n; ++k)
            add(Tri{poly[fan], poly[(fan + k) % n], poly[(fan + k + 1) % n]}, patch);
          continue;
        }
      }
      // CCW about +axis has normal +axis: right when la (behind) is the higher label.
      if (la < lb) std::swap(q[1], q[3]);
      const auto P = [&](int m) -> const Vec3& { return out_.positions[std::size_t(q[std::size_t(m)])]; };
      if ((P(0) - P(2)).squaredNorm() <= (P(1) - P(3)).squaredNorm()) {
        add(Tri{q[0], q[1], q[2]}, patch);
        add(Tri{q[0], q[2], q[3]}, patch);
      } else {
        add(Tri{q[1], q[2], q[3]}, patch);
        add(Tri{q[1], q[3], q[0]}, patch);
      }
    }
  }

  void add(const Tri& t, std::int32_t patch) {
    out_.triangles.push_back(t);
    out_.triangle_patch.push_back(patch);
  }

  const LabelSource& src_;
  std::array<int, 3> pd_;
  SurfaceNetsReport& rep_;
  MeshSoup out_;
  std::vector<CellRecord> cells_;
  std::unordered_map<std::uint64_t, std::size_t> cell_index_;
  std::unordered_map<std::uint64_t, Vec3> crossings_;
  struct FaceSegments {
    std::array<std::array<std::uint64_t, 2>, 2> seg;  // global edge keys joined by each segment
    int same = 0;  // cells in which both segments are in one group
  };
  struct PairHash {
    std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& p) const {
      return std::hash<std::uint64_t>()(p.first * 0x9E3779B97F4A7C15ull ^ p.second);
    }
  };
  std::unordered_map<std::uint64_t, FaceSegments> two_segment_faces_;
  // (doubled face key, crossing edge key) -> the vertex inserted on that face's segment
  std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, std::int32_t, PairHash> split_vertex_;
  std::unordered_set<std::uint64_t> ambiguous_faces_;
};

// ---- the scalar field as labels inside = 1, outside = 0 -------------------------------
constexpr double kOutsideValue = 1e300;  // the virtual layer around the grid

class FieldSource final : public LabelSource {
 public:
  FieldSource(const ScalarGrid& f, double iso, const SurfaceNetsOptions& o) : f_(f), iso_(iso), o_(o) {
    pad_ = o.close_at_border ? 1 : 0;
  }
  int pad() const { return pad_; }
  bool real(int I, int J, int K) const { return f_.spec.contains(I - pad_, J - pad_, K - pad_); }
  double value(int I, int J, int K) const {
    if (!real(I, J, K)) return kOutsideValue;
    return f_.values[f_.spec.index(I - pad_, J - pad_, K - pad_)] - iso_;
  }
  Vec3 pos(const Node& n) const { return f_.spec.node(n[0] - pad_, n[1] - pad_, n[2] - pad_); }
  std::int32_t label(int I, int J, int K) const override { return value(I, J, K) < 0.0 ? 1 : 0; }

  Vec3 crossing(const Node& n, int axis) const override {
    Node m = n;
    m[std::size_t(axis)] += 1;
    const bool rn = real(n[0], n[1], n[2]), rm = real(m[0], m[1], m[2]);
    const Vec3 pn = pos(n), pm = pos(m);
    double t;
    if (!rn || !rm) {
      t = rn ? 1e-3 : 1.0 - 1e-3;  // closes just beyond the grid border
    } else if (o_.inside_function) {
      const bool in0 = label(n[0], n[1], n[2]) == 1;
      double lo = 0.0, hi = 1.0;  // inside(lo) == in0, inside(hi) != in0
      for (int s = 0; s < o_.bisection_steps; ++s) {
        const double mid = 0.5 * (lo + hi);
        if (o_.inside_function(pn + mid * (pm - pn)) == in0) lo = mid;
        else hi = mid;
      }
      t = std::clamp(0.5 * (lo + hi), o_.min_edge_fraction, 1.0 - o_.min_edge_fraction);
    } else {
      const double v0 = value(n[0], n[1], n[2]), v1 = value(m[0], m[1], m[2]);
      t = v0 / (v0 - v1);
      if (!(t >= o_.min_edge_fraction)) t = o_.min_edge_fraction;
      if (t > 1.0 - o_.min_edge_fraction) t = 1.0 - o_.min_edge_fraction;
    }
    return pn + t * (pm - pn);
  }

  bool connects(std::int32_t x, std::int32_t /*y*/, const std::array<Node, 4>& c) const override {
    bool all_real = true;
    for (const Node& n : c) all_real = all_real && real(n[0], n[1], n[2]);
    bool inside_connected;
    if (o_.inside_function && all_real) {
      inside_connected = o_.inside_function(face_centre(c));
    } else {
      // Asymptotic decider (as marching_cubes): the inside diagonal is connected when its
      // product of values exceeds the outside diagonal's.
      const double v0 = value(c[0][0], c[0][1], c[0][2]), v1 = value(c[1][0], c[1][1], c[1][2]);
      const double v2 = value(c[2][0], c[2][1], c[2][2]), v3 = value(c[3][0], c[3][1], c[3][2]);
      const bool even_inside = v0 < 0.0;
      const double pin = even_inside ? v0 * v2 : v1 * v3, pout = even_inside ? v1 * v3 : v0 * v2;
      inside_connected = pin > pout;
    }
    return x == 1 ? inside_connected : !inside_connected;
  }

  // The face centre from the face's lowest node only, so both cells compute the same bits.
  Vec3 face_centre(const std::array<Node, 4>& c) const {
    Node lo = c[0], hi = c[0];
    for (const Node& n : c)
      for (int a = 0; a < 3; ++a) {
        lo[std::size_t(a)] = std::min(lo[std::size_t(a)], n[std::size_t(a)]);
        hi[std::size_t(a)] = std::max(hi[std::size_t(a)], n[std::size_t(a)]);
      }
    Vec3 p = pos(lo);
    for (int a = 0; a < 3; ++a)
      if (hi[std::size_t(a)] != lo[std::size_t(a)]) p[a] += 0.5 * f_.spec.spacing;
    return p;
  }

 private:
  const ScalarGrid& f_;
  double iso_;
  const SurfaceNetsOptions& o_;
  int pad_ = 1;
};

// ---- material labels --------------------------------------------------------------------
class LabelGridSource final : public LabelSource {
 public:
  LabelGridSource(const LabelGrid& g, const std::vector<ScalarGrid>* fields, const MultiMaterialOptions& o)
      : g_(g), fields_(fields), o_(o) {
    pad_ = o.close_at_border ? 1 : 0;
  }
  int pad() const { return pad_; }
  bool real(int I, int J, int K) const { return g_.spec.contains(I - pad_, J - pad_, K - pad_); }
  Vec3 pos(const Node& n) const { return g_.spec.node(n[0] - pad_, n[1] - pad_, n[2] - pad_); }
  std::int32_t label(int I, int J, int K) const override {
    if (!real(I, J, K)) return 0;
    return g_.labels[g_.spec.index(I - pad_, J - pad_, K - pad_)];
  }
  double field(std::int32_t l, const Node& n) const {
    return (*fields_)[std::size_t(l)].values[g_.spec.index(n[0] - pad_, n[1] - pad_, n[2] - pad_)];
  }

  Vec3 crossing(const Node& n, int axis) const override {
    Node m = n;
    m[std::size_t(axis)] += 1;
    const bool rn = real(n[0], n[1], n[2]), rm = real(m[0], m[1], m[2]);
    const std::int32_t ln = label(n[0], n[1], n[2]), lm = label(m[0], m[1], m[2]);
    const Vec3 pn = pos(n), pm = pos(m);
    double t = 0.5;
    if (!rn || !rm) {
      t = rn ? 1e-3 : 1.0 - 1e-3;
    } else if (o_.label_function) {
      double lo = 0.0, hi = 1.0;  // label(lo) == ln, label(hi) != ln
      for (int s = 0; s < o_.bisection_steps; ++s) {
        const double mid = 0.5 * (lo + hi);
        if (o_.label_function(pn + mid * (pm - pn)) == ln) lo = mid;
        else hi = mid;
      }
      t = 0.5 * (lo + hi);
    } else if (fields_) {
      const double gn = field(ln, n) - field(lm, n), gm = field(ln, m) - field(lm, m);
      if (gn < gm) t = gn / (gn - gm);
    }
    if (rn && rm) t = std::clamp(t, o_.min_edge_fraction, 1.0 - o_.min_edge_fraction);
    return pn + t * (pm - pn);
  }

  // As extract_multi_material: the label at the face centre, else the mean of f_x - f_y,
  // else the higher label.
  bool connects(std::int32_t x, std::int32_t y, const std::array<Node, 4>& c) const override {
    bool all_real = true;
    for (const Node& n : c) all_real = all_real && real(n[0], n[1], n[2]);
    if (all_real && o_.label_function) {
      Node lo = c[0], hi = c[0];
      for (const Node& n : c)
        for (int a = 0; a < 3; ++a) {
          lo[std::size_t(a)] = std::min(lo[std::size_t(a)], n[std::size_t(a)]);
          hi[std::size_t(a)] = std::max(hi[std::size_t(a)], n[std::size_t(a)]);
        }
      Vec3 centre = pos(lo);
      for (int a = 0; a < 3; ++a)
        if (hi[std::size_t(a)] != lo[std::size_t(a)]) centre[a] += 0.5 * g_.spec.spacing;
      const std::int32_t l = o_.label_function(centre);
      if (l == x) return true;
      if (l == y) return false;
    } else if (all_real && fields_) {
      double s = 0.0;
      for (const Node& n : c) s += field(x, n) - field(y, n);
      if (s < 0.0) return true;
      if (s > 0.0) return false;
    }
    return x > y;
  }

 private:
  const LabelGrid& g_;
  const std::vector<ScalarGrid>* fields_;
  const MultiMaterialOptions& o_;
  int pad_ = 1;
};

MeshSoup run_multi(const LabelGrid& grid, const std::vector<ScalarGrid>* fields, const MultiMaterialOptions& options,
                   SurfaceNetsReport* report) {
  check_label_grid(grid, "surface nets");
  if (!(options.min_edge_fraction > 0.0 && options.min_edge_fraction < 0.5))
    throw InvalidInput("surface nets: min_edge_fraction must be in (0, 0.5)");
  if (options.bisection_steps < 1 || options.bisection_steps > 60)
    throw InvalidInput("surface nets: bisection_steps must be in [1, 60]");
  if (options.relax_iterations < 0) throw InvalidInput("surface nets: relax_iterations must be >= 0");
  SurfaceNetsReport local;
  SurfaceNetsReport& rep = report ? *report : local;
  rep = SurfaceNetsReport{};
  const LabelGridSource src(grid, fields, options);
  std::array<int, 3> pd;
  for (int a = 0; a < 3; ++a) pd[std::size_t(a)] = grid.spec.dims[std::size_t(a)] + 2 * src.pad();
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> first_use;
  MeshSoup soup = DualExtractor(src, pd, rep).run([&](std::int32_t a, std::int32_t b) {
    return first_use.emplace(std::pair{a, b}, static_cast<std::int32_t>(first_use.size())).first->second;
  });
  // Patches sorted by label pair, as extract_multi_material names and orders them.
  std::vector<std::int32_t> remap(first_use.size());
  std::int32_t next = 0;
  for (const auto& [pair, id] : first_use) {
    remap[std::size_t(id)] = next++;
    const std::string& na = grid.material_names[std::size_t(pair.first)];
    const std::string& nb = grid.material_names[std::size_t(pair.second)];
    soup.patches.push_back(PatchInfo{na + "|" + nb, na, nb});
  }
  for (auto& t : soup.triangle_patch) t = remap[std::size_t(t)];
  rep.patches = soup.patches.size();
  if (options.rounded && options.relax_iterations > 0 && !soup.triangles.empty())
    relax_in_cells(soup, grid.spec, options.relax_iterations);
  if (soup.positions.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidInput("surface nets: more than 2^31 vertices");
  return soup;
}

}  // namespace

MeshSoup surface_nets(const ScalarGrid& field, double iso, const SurfaceNetsOptions& options,
                      SurfaceNetsReport* report) {
  check_scalar_grid(field, "surface_nets: field");
  if (!std::isfinite(iso)) throw InvalidInput("surface_nets: iso-value is not finite");
  if (!(options.min_edge_fraction > 0.0 && options.min_edge_fraction < 0.5))
    throw InvalidInput("surface_nets: min_edge_fraction must be in (0, 0.5)");
  if (options.bisection_steps < 1 || options.bisection_steps > 60)
    throw InvalidInput("surface_nets: bisection_steps must be in [1, 60]");
  SurfaceNetsReport local;
  SurfaceNetsReport& rep = report ? *report : local;
  rep = SurfaceNetsReport{};
  const FieldSource src(field, iso, options);
  std::array<int, 3> pd;
  for (int a = 0; a < 3; ++a) pd[std::size_t(a)] = field.spec.dims[std::size_t(a)] + 2 * src.pad();
  MeshSoup soup = DualExtractor(src, pd, rep).run([](std::int32_t, std::int32_t) { return std::int32_t(0); });
  soup.patches = {options.patch};
  rep.patches = 1;
  if (soup.positions.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidInput("surface_nets: more than 2^31 vertices");
  return soup;
}

MeshSoup surface_nets_multi_label(const LabelGrid& grid, const MultiMaterialOptions& options,
                                  SurfaceNetsReport* report) {
  return run_multi(grid, nullptr, options, report);
}

MeshSoup surface_nets_multi_label(const LabelGrid& grid, const std::vector<ScalarGrid>& fields,
                                  const MultiMaterialOptions& options, SurfaceNetsReport* report) {
  if (fields.size() != grid.material_names.size())
    throw InvalidInput("surface nets: " + std::to_string(fields.size()) + " fields for " +
                       std::to_string(grid.material_names.size()) + " labels");
  for (std::size_t l = 0; l < fields.size(); ++l) {
    if (!(fields[l].spec == grid.spec))
      throw InvalidInput("surface nets: field " + std::to_string(l) + " ('" + grid.material_names[l] +
                         "') has a different grid than the labels");
    check_scalar_grid(fields[l], ("surface nets field '" + grid.material_names[l] + "'").c_str());
  }
  return run_multi(grid, &fields, options, report);
}

}  // namespace whet
