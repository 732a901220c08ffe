// Multi-material marching cubes. See kernel/multi_material.h and docs/multi-material.md.
//
// Per cube: every face is cut by straight segments between the crossing points of its
// bichromatic edges (and a face junction point when the face has three or four labels);
// the segments of the six faces form closed graphs on the cube's boundary, one per
// connected component. A two-label component is a single loop and is triangulated as a
// disk (a triangle, two triangles by the shorter diagonal, or a fan around its mean);
// a component with three or more labels is coned from one junction point inside the
// cube. Face segments depend on the face alone, so neighbouring cubes agree and every
// label's boundary is closed.
#include "kernel/multi_material.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>

#include "kernel/cell_relaxation.h"
#include "kernel/errors.h"

namespace whet {
namespace {

// Face corner lists, CCW seen from outside the cube (corner c = x + 2y + 4z).
constexpr int kFaceCorners[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4},
                                    {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
constexpr int kFaceAxis[6] = {0, 0, 1, 1, 2, 2};

struct Segment {
  std::int32_t p, q;       // global point ids
  std::int32_t left, right;  // labels on the left / right of p->q seen from outside the cube
};

class Extractor {
 public:
  Extractor(const LabelGrid& grid, const std::vector<ScalarGrid>* fields, const MultiMaterialOptions& opt,
            MultiMaterialReport& report)
      : g_(grid), fields_(fields), opt_(opt), rep_(report) {
    pad_ = opt.close_at_border ? 1 : 0;
    for (int a = 0; a < 3; ++a) pd_[a] = grid.spec.dims[a] + 2 * pad_;
  }

  MeshSoup run() {
    const std::size_t n = g_.material_names.size();
    for (int k = 0; k + 1 < pd_[2]; ++k)
      for (int j = 0; j + 1 < pd_[1]; ++j)
        for (int i = 0; i + 1 < pd_[0]; ++i) cube(i, j, k);
    // Patches sorted by label pair.
    std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
    for (auto& [key, id] : patch_of_pair_) pairs.push_back(key);
    std::sort(pairs.begin(), pairs.end());
    std::vector<std::int32_t> remap(pairs.size());
    out_.patches.clear();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      remap[static_cast<std::size_t>(patch_of_pair_[pairs[i]])] = static_cast<std::int32_t>(i);
      const auto& [a, b] = pairs[i];
      out_.patches.push_back(PatchInfo{g_.material_names[std::size_t(a)] + "|" + g_.material_names[std::size_t(b)],
                                       g_.material_names[std::size_t(a)], g_.material_names[std::size_t(b)]});
    }
    for (auto& t : out_.triangle_patch) t = remap[static_cast<std::size_t>(t)];
    (void)n;
    rep_.triangles = out_.triangles.size();
    rep_.patches = out_.patches.size();
    return std::move(out_);
  }

 private:
  bool real(int i, int j, int k) const {
    i -= pad_, j -= pad_, k -= pad_;
    return g_.spec.contains(i, j, k);
  }
  std::int32_t label(int i, int j, int k) const {
    if (!real(i, j, k)) return 0;
    return g_.labels[g_.spec.index(i - pad_, j - pad_, k - pad_)];
  }
  Vec3 pos(int i, int j, int k) const { return g_.spec.node(i - pad_, j - pad_, k - pad_); }
  std::int64_t node_key(int i, int j, int k) const {
    return std::int64_t(i) + std::int64_t(pd_[0]) * (std::int64_t(j) + std::int64_t(pd_[1]) * std::int64_t(k));
  }
  double field(std::int32_t l, int i, int j, int k) const {
    return (*fields_)[std::size_t(l)].values[g_.spec.index(i - pad_, j - pad_, k - pad_)];
  }

  // Crossing point on the grid edge from node u = (i,j,k) along +axis.
  std::int32_t edge_point(int i, int j, int k, int axis) {
    const std::int64_t key = node_key(i, j, k) * 3 + axis;
    auto it = edge_points_.find(key);
    if (it != edge_points_.end()) return it->second;
    int i2 = i, j2 = j, k2 = k;
    (axis == 0 ? i2 : axis == 1 ? j2 : k2) += 1;
    const std::int32_t lu = label(i, j, k), lv = label(i2, j2, k2);
    const Vec3 pu = pos(i, j, k), pv = pos(i2, j2, k2);
    const bool ru = real(i, j, k), rv = real(i2, j2, k2);
    double t = 0.5;
    if (!ru || !rv) {
      t = ru ? 1e-3 : 1.0 - 1e-3;  // closes just beyond the grid border
    } else if (opt_.label_function) {
      double lo = 0.0, hi = 1.0;  // label(lo) == lu, label(hi) != lu
      for (int s = 0; s < opt_.bisection_steps; ++s) {
        const double mid = 0.5 * (lo + hi);
        if (opt_.label_function(pu + mid * (pv - pu)) == lu) lo = mid;
        else hi = mid;
      }
      t = 0.5 * (lo + hi);
    } else if (fields_) {
      const double gu = field(lu, i, j, k) - field(lv, i, j, k);
      const double gv = field(lu, i2, j2, k2) - field(lv, i2, j2, k2);
      if (gu < gv) t = gu / (gu - gv);
    }
    if (ru && rv) t = std::clamp(t, opt_.min_edge_fraction, 1.0 - opt_.min_edge_fraction);
    const auto id = static_cast<std::int32_t>(out_.positions.size());
    out_.positions.push_back(pu + t * (pv - pu));
    edge_points_.emplace(key, id);
    ++rep_.crossed_edges;
    return id;
  }

  // Ambiguous face X Y X Y: true when label x (on one diagonal) is connected across it.
  bool connects(std::int32_t x, std::int32_t y, const std::array<std::array<int, 3>, 4>& c) {
    if (opt_.label_function) {
      bool all_real = true;
      for (const auto& n : c) all_real = all_real && real(n[0], n[1], n[2]);
      if (all_real) {
        // The centre from the face's lowest node only, so both cubes of the face compute
        // bit-identical coordinates (and the same label on a surface through it).
        std::array<int, 3> lo = c[0], hi = c[0];
        for (const auto& n : c)
          for (int a = 0; a < 3; ++a) {
            lo[std::size_t(a)] = std::min(lo[std::size_t(a)], n[std::size_t(a)]);
            hi[std::size_t(a)] = std::max(hi[std::size_t(a)], n[std::size_t(a)]);
          }
        Vec3 centre = pos(lo[0], lo[1], lo[2]);
        for (int a = 0; a < 3; ++a)
          if (hi[std::size_t(a)] != lo[std::size_t(a)]) centre[a] += 0.5 * g_.spec.spacing;
        const std::int32_t l = opt_.label_function(centre);
        if (l == x) return true;
        if (l == y) return false;
      }
    } else if (fields_) {
      bool all_real = true;
      for (const auto& n : c) all_real = all_real && real(n[0], n[1], n[2]);
      if (all_real) {
        double s = 0.0;
        for (const auto& n : c) s += field(x, n[0], n[1], n[2]) - field(y, n[0], n[1], n[2]);
        if (s < 0.0) return true;
        if (s > 0.0) return false;
      }
    }
    return x > y;  // fixed rule: the higher label (a material over "outside") connects
  }

  void cube(int i, int j, int k) {
    std::array<std::int32_t, 8> lab;
    bool uniform = true;
    for (int c = 0; c < 8; ++c) {
      lab[std::size_t(c)] = label(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      uniform = uniform && lab[std::size_t(c)] == lab[0];
    }
    if (uniform) return;

    segs_.clear();
    junction_points_.clear();
    for (int f = 0; f < 6; ++f) face(i, j, k, f, lab);
    if (segs_.empty()) return;

    // Connected components of the segment graph (union-find over local point slots).
    local_.clear();
    auto slot = [&](std::int32_t p) {
      for (std::size_t s = 0; s < local_.size(); ++s)
        if (local_[s] == p) return static_cast<int>(s);
      local_.push_back(p);
      return static_cast<int>(local_.size() - 1);
    };
    std::vector<std::array<int, 2>> sl(segs_.size());
    for (std::size_t s = 0; s < segs_.size(); ++s) sl[s] = {slot(segs_[s].p), slot(segs_[s].q)};
    std::vector<int> parent(local_.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
      while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
      return x;
    };
    for (const auto& s : sl) parent[std::size_t(find(s[0]))] = find(s[1]);
    std::vector<int> roots;
    for (std::size_t s = 0; s < local_.size(); ++s) {
      const int r = find(static_cast<int>(s));
      if (std::find(roots.begin(), roots.end(), r) == roots.end()) roots.push_back(r);
    }
    for (int r : roots) {
      std::vector<std::size_t> comp;
      for (std::size_t s = 0; s < segs_.size(); ++s)
        if (find(sl[s][0]) == r) comp.push_back(s);
      component(comp, sl);
    }
  }

  void emit(std::int32_t a, std::int32_t b, std::int32_t p, std::int32_t q, std::int32_t r) {
    const std::pair<std::int32_t, std::int32_t> key{a, b};
    auto it = patch_of_pair_.find(key);
    if (it == patch_of_pair_.end())
      it = patch_of_pair_.emplace(key, static_cast<std::int32_t>(patch_of_pair_.size())).first;
    out_.triangles.push_back(Tri{p, q, r});
    out_.triangle_patch.push_back(it->second);
  }

  std::int32_t new_point(const Vec3& x) {
    out_.positions.push_back(x);
    return static_cast<std::int32_t>(out_.positions.size() - 1);
  }

  void component(const std::vector<std::size_t>& comp, const std::vector<std::array<int, 2>>& sl) {
    std::vector<std::int32_t> labels;
    for (std::size_t s : comp) {
      for (std::int32_t l : {segs_[s].left, segs_[s].right})
        if (std::find(labels.begin(), labels.end(), l) == labels.end()) labels.push_back(l);
    }
    if (labels.size() == 2) {
      if (two_label_loop(comp, sl)) return;
      ++rep_.nonsimple_cells;  // not a single loop: cone it (never seen by construction)
    } else {
      ++rep_.junction_cells;
      if (!simple(comp, sl, labels)) ++rep_.nonsimple_cells;
    }
    // Cone from a junction point: the mean of the component's face junction points, or of
    // all its points when it has none.
    Vec3 c = Vec3::Zero();
    int n = 0;
    for (std::size_t s : comp)
      for (std::int32_t p : {segs_[s].p, segs_[s].q})
        if (std::find(junction_points_.begin(), junction_points_.end(), p) != junction_points_.end()) {
          c += out_.positions[std::size_t(p)];
          ++n;
        }
    if (n == 0) {
      for (std::size_t s : comp) c += out_.positions[std::size_t(segs_[s].p)] + out_.positions[std::size_t(segs_[s].q)];
      n = static_cast<int>(2 * comp.size());
    }
    const std::int32_t centre = new_point(c / double(n));
    for (std::size_t s : comp) {
      const Segment& g = segs_[s];
      if (g.left < g.right) emit(g.left, g.right, centre, g.p, g.q);
      else emit(g.right, g.left, centre, g.q, g.p);
    }
  }

  // Each label's boundary in the component is one cycle and each pair's segments are one
  // path: then the cone is two-manifold at its centre.
  bool simple(const std::vector<std::size_t>& comp, const std::vector<std::array<int, 2>>& sl,
              const std::vector<std::int32_t>& labels) {
    auto components_of = [&](auto&& pick) {
      std::vector<int> parent(local_.size()), degree(local_.size(), 0);
      std::iota(parent.begin(), parent.end(), 0);
      auto find = [&](int x) {
        while (parent[std::size_t(x)] != x) x = parent[std::size_t(x)];
        return x;
      };
      for (std::size_t s : comp)
        if (pick(segs_[s])) {
          ++degree[std::size_t(sl[s][0])];
          ++degree[std::size_t(sl[s][1])];
          parent[std::size_t(find(sl[s][0]))] = find(sl[s][1]);
        }
      int count = 0, max_degree = 0;
      for (std::size_t v = 0; v < local_.size(); ++v)
        if (degree[v] > 0) {
          if (find(static_cast<int>(v)) == static_cast<int>(v)) ++count;
          max_degree = std::max(max_degree, degree[v]);
        }
      return std::pair<int, int>{count, max_degree};
    };
    for (std::int32_t x : labels) {
      const auto [count, deg] = components_of([&](const Segment& g) { return g.left == x || g.right == x; });
      if (count != 1 || deg != 2) return false;
    }
    for (std::size_t a = 0; a < labels.size(); ++a)
      for (std::size_t b = a + 1; b < labels.size(); ++b) {
        const std::int32_t x = labels[a], y = labels[b];
        const auto [count, deg] = components_of([&](const Segment& g) {
          return (g.left == x && g.right == y) || (g.left == y && g.right == x);
        });
        if (count > 1 || deg > 2) return false;
      }
    return true;
  }

  bool two_label_loop(const std::vector<std::size_t>& comp, const std::vector<std::array<int, 2>>& sl) {
    // Orient every segment with the lower label on its left, chain them.
    std::map<std::int32_t, std::int32_t> next;
    std::int32_t a = 0, b = 0;
    for (std::size_t s : comp) {
      Segment g = segs_[s];
      if (g.left > g.right) {
        std::swap(g.p, g.q);
        std::swap(g.left, g.right);
      }
      a = g.left, b = g.right;
      if (!next.emplace(g.p, g.q).second) return false;
    }
    (void)sl;
    std::vector<std::int32_t> loop{next.begin()->first};
    while (true) {
      auto it = next.find(loop.back());
      if (it == next.end()) return false;
      if (it->second == loop.front()) break;
      loop.push_back(it->second);
      if (loop.size() > next.size()) return false;
    }
    if (loop.size() != next.size()) return false;
    const auto P = [&](std::size_t i) -> const Vec3& { return out_.positions[std::size_t(loop[i])]; };
    if (loop.size() == 3) {
      emit(a, b, loop[0], loop[1], loop[2]);
    } else if (loop.size() == 4) {
      if ((P(0) - P(2)).squaredNorm() <= (P(1) - P(3)).squaredNorm()) {
        emit(a, b, loop[0], loop[1], loop[2]);
        emit(a, b, loop[0], loop[2], loop[3]);
      } else {
        emit(a, b, loop[1], loop[2], loop[3]);
        emit(a, b, loop[1], loop[3], loop[0]);
      }
    } else {
      Vec3 c = Vec3::Zero();
      for (std::size_t i = 0; i < loop.size(); ++i) c += P(i);
      const std::int32_t centre = new_point(c / double(loop.size()));
      for (std::size_t i = 0; i < loop.size(); ++i) emit(a, b, centre, loop[i], loop[(i + 1) % loop.size()]);
    }
    return true;
  }

  // Segments of face f of cube (i,j,k), appended to segs_ (orientation seen from outside).
  void face(int i, int j, int k, int f, const std::array<std::int32_t, 8>& lab) {
    std::array<std::int32_t, 4> l;
    std::array<std::array<int, 3>, 4> node;
    for (int c = 0; c < 4; ++c) {
      const int corner = kFaceCorners[f][c];
      l[std::size_t(c)] = lab[std::size_t(corner)];
      node[std::size_t(c)] = {i + (corner & 1), j + ((corner >> 1) & 1), k + ((corner >> 2) & 1)};
    }
    std::array<bool, 4> bi;
    int nb = 0;
    for (int e = 0; e < 4; ++e) {
      bi[std::size_t(e)] = l[std::size_t(e)] != l[std::size_t((e + 1) % 4)];
      nb += bi[std::size_t(e)] ? 1 : 0;
    }
    if (nb == 0) return;
    // Crossing point of face edge e (between face corners e and e+1).
    auto P = [&](int e) {
      const auto& u = node[std::size_t(e)];
      const auto& v = node[std::size_t((e + 1) % 4)];
      const auto& lo = (u[0] + u[1] + u[2] < v[0] + v[1] + v[2]) ? u : v;
      int axis = 0;
      while (u[std::size_t(axis)] == v[std::size_t(axis)]) ++axis;
      return edge_point(lo[0], lo[1], lo[2], axis);
    };
    auto L = [&](int c) { return l[std::size_t(((c % 4) + 4) % 4)]; };
    if (nb == 2) {
      int e0 = -1, e1 = -1;
      for (int e = 0; e < 4; ++e)
        if (bi[std::size_t(e)]) (e0 < 0 ? e0 : e1) = e;
      segs_.push_back(Segment{P(e0), P(e1), L(e1 + 1), L(e0 + 1)});
      return;
    }
    const bool two_diag = nb == 4 && (l[0] == l[2] || l[1] == l[3]);
    if (two_diag) {
      bool cut_odd;  // cut off corners 1 and 3 (corners 0 and 2 connected)
      if (l[0] == l[2] && l[1] == l[3]) {
        ++rep_.ambiguous_faces;
        cut_odd = connects(l[0], l[1], node);
      } else {
        cut_odd = l[0] == l[2];
      }
      for (int c : cut_odd ? std::array<int, 2>{1, 3} : std::array<int, 2>{0, 2}) {
        const int before = (c + 3) % 4;  // edge between corner c-1 and c
        segs_.push_back(Segment{P(before), P(c), L(c - 1), L(c)});
      }
      return;
    }
    // Three or four labels: a junction point on the face.
    const auto& m = node[0];
    std::int64_t key = 0;
    {
      std::array<int, 3> lo = m;
      for (const auto& n : node)
        if (n[0] + n[1] + n[2] < lo[0] + lo[1] + lo[2]) lo = n;
      key = node_key(lo[0], lo[1], lo[2]) * 3 + kFaceAxis[f];
    }
    std::array<std::int32_t, 4> pts{-1, -1, -1, -1};
    for (int e = 0; e < 4; ++e)
      if (bi[std::size_t(e)]) pts[std::size_t(e)] = P(e);
    std::int32_t fp;
    auto it = face_points_.find(key);
    if (it != face_points_.end()) {
      fp = it->second;
    } else {
      Vec3 c = Vec3::Zero();
      for (auto p : pts)
        if (p >= 0) c += out_.positions[std::size_t(p)];
      fp = new_point(c / double(nb));
      face_points_.emplace(key, fp);
      ++rep_.junction_faces;
    }
    junction_points_.push_back(fp);
    for (int e = 0; e < 4; ++e)
      if (bi[std::size_t(e)]) segs_.push_back(Segment{pts[std::size_t(e)], fp, L(e), L(e + 1)});
  }

  const LabelGrid& g_;
  const std::vector<ScalarGrid>* fields_;
  const MultiMaterialOptions& opt_;
  MultiMaterialReport& rep_;
  int pad_ = 1;
  std::array<int, 3> pd_{};
  MeshSoup out_;
  std::unordered_map<std::int64_t, std::int32_t> edge_points_, face_points_;
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> patch_of_pair_;
  std::vector<Segment> segs_;
  std::vector<std::int32_t> junction_points_, local_;
};

void check_options(const MultiMaterialOptions& o) {
  if (!(o.min_edge_fraction > 0.0 && o.min_edge_fraction < 0.5))
    throw InvalidInput("multi-material extraction: min_edge_fraction must be in (0, 0.5)");
  if (o.bisection_steps < 1 || o.bisection_steps > 60)
    throw InvalidInput("multi-material extraction: bisection_steps must be in [1, 60]");
  if (o.relax_iterations < 0) throw InvalidInput("multi-material extraction: relax_iterations must be >= 0");
}

MeshSoup extract(const LabelGrid& grid, const std::vector<ScalarGrid>* fields, const MultiMaterialOptions& options,
                 MultiMaterialReport* report) {
  check_label_grid(grid, "multi-material extraction");
  check_options(options);
  MultiMaterialReport local;
  MultiMaterialReport& rep = report ? *report : local;
  rep = MultiMaterialReport{};
  MeshSoup soup = Extractor(grid, fields, options, rep).run();
  if (options.rounded && options.relax_iterations > 0 && !soup.triangles.empty())
    relax_in_cells(soup, grid.spec, options.relax_iterations);
  return soup;
}

}  // namespace

MeshSoup extract_multi_material(const LabelGrid& grid, const MultiMaterialOptions& options,
                                MultiMaterialReport* report) {
  return extract(grid, nullptr, options, report);
}

MeshSoup extract_multi_material(const LabelGrid& grid, const std::vector<ScalarGrid>& fields,
                                const MultiMaterialOptions& options, MultiMaterialReport* report) {
  if (fields.size() != grid.material_names.size())
    throw InvalidInput("multi-material extraction: " + std::to_string(fields.size()) + " fields for " +
                       std::to_string(grid.material_names.size()) + " labels");
  for (std::size_t l = 0; l < fields.size(); ++l) {
    if (!(fields[l].spec == grid.spec))
      throw InvalidInput("multi-material extraction: field " + std::to_string(l) + " ('" +
                         grid.material_names[l] + "') has a different grid than the labels");
    check_scalar_grid(fields[l], ("multi-material field '" + grid.material_names[l] + "'").c_str());
  }
  return extract(grid, &fields, options, report);
}

MaterialClosure material_closure(const MeshSoup& soup) {
  if (!soup.labelled()) throw InvalidInput("material_closure: the soup has no patch labels");
  if (soup.triangle_patch.size() != soup.triangles.size())
    throw InvalidInput("material_closure: triangle_patch size differs from the triangle count");
  MaterialClosure out;
  std::map<std::string, std::size_t> index;
  std::vector<std::map<std::pair<std::int32_t, std::int32_t>, int>> directed;
  auto material = [&](const std::string& name) {
    auto [it, inserted] = index.emplace(name, out.materials.size());
    if (inserted) {
      out.materials.push_back(name);
      directed.emplace_back();
      out.signed_volumes.push_back(0.0);
    }
    return it->second;
  };
  const auto np = static_cast<std::int32_t>(soup.positions.size());
  for (std::size_t t = 0; t < soup.triangles.size(); ++t) {
    const auto pi = soup.triangle_patch[t];
    if (pi < 0 || std::size_t(pi) >= soup.patches.size())
      throw InvalidInput("material_closure: triangle " + std::to_string(t) + " has patch " + std::to_string(pi));
    const Tri& tri = soup.triangles[t];
    for (auto v : tri)
      if (v < 0 || v >= np) throw InvalidInput("material_closure: triangle " + std::to_string(t) + " index out of range");
    const PatchInfo& info = soup.patches[std::size_t(pi)];
    if (info.front_material == info.back_material) continue;
    for (int side = 0; side < 2; ++side) {
      const std::size_t m = material(side == 0 ? info.back_material : info.front_material);
      // back material: as is (normal points out of it); front material: flipped
      const Tri o = side == 0 ? tri : Tri{tri[0], tri[2], tri[1]};
      for (int e = 0; e < 3; ++e) ++directed[m][{o[std::size_t(e)], o[std::size_t((e + 1) % 3)]}];
      const Vec3& a = soup.positions[std::size_t(o[0])];
      out.signed_volumes[m] += a.dot(soup.positions[std::size_t(o[1])].cross(soup.positions[std::size_t(o[2])])) / 6.0;
    }
  }
  out.bad_edges.assign(out.materials.size(), 0);
  for (std::size_t m = 0; m < out.materials.size(); ++m)
    for (const auto& [e, count] : directed[m]) {
      auto it = directed[m].find({e.second, e.first});
      if (count != 1 || it == directed[m].end() || it->second != 1) ++out.bad_edges[m];
    }
  return out;
}

}  // namespace whet
