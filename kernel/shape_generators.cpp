// Exact ground-truth generators. See kernel/shape_generators.h.
#include "kernel/shape_generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "kernel/errors.h"
#include "kernel/multi_material.h"

namespace whet {
namespace {

// Label names: "outside" then the materials in order (the "outside" entry carves).
std::vector<std::string> label_names(const std::vector<std::string>& materials) {
  std::vector<std::string> names{"outside"};
  std::set<std::string> seen;
  for (const auto& m : materials) {
    if (m.empty()) throw InvalidInput("shape generator: empty material name");
    if (!seen.insert(m).second) throw InvalidInput("shape generator: material '" + m + "' listed twice");
    if (m != "outside") names.push_back(m);
  }
  if (names.size() < 2) throw InvalidInput("shape generator: no material");
  return names;
}

std::vector<double> unique_sorted(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

// Collects triangles per label pair and writes the soup with sorted patches.
class PatchSink {
 public:
  explicit PatchSink(std::vector<std::string> names) : names_(std::move(names)) {}
  MeshSoup soup;
  // Adds triangle (p, q, r) of the interface between labels la and lb, oriented so that
  // its normal agrees with `towards_lower` (the direction into the lower label).
  void add(std::int32_t la, std::int32_t lb, std::int32_t p, std::int32_t q, std::int32_t r, const Vec3& towards_lower) {
    if (p == q || q == r || r == p) return;
    const Vec3& a = soup.positions[std::size_t(p)];
    const Vec3 n = (soup.positions[std::size_t(q)] - a).cross(soup.positions[std::size_t(r)] - a);
    if (n.dot(towards_lower) < 0.0) std::swap(q, r);
    const std::pair<std::int32_t, std::int32_t> key{std::min(la, lb), std::max(la, lb)};
    auto it = ids_.emplace(key, static_cast<std::int32_t>(ids_.size())).first;
    soup.triangles.push_back(Tri{p, q, r});
    soup.triangle_patch.push_back(it->second);
  }
  MeshSoup finish(const Transform& placement) {
    std::vector<std::int32_t> remap(ids_.size());
    std::int32_t i = 0;
    for (const auto& [key, id] : ids_) {  // std::map: sorted by pair
      remap[std::size_t(id)] = i++;
      soup.patches.push_back(PatchInfo{names_[std::size_t(key.first)] + "|" + names_[std::size_t(key.second)],
                                       names_[std::size_t(key.first)], names_[std::size_t(key.second)]});
    }
    for (auto& t : soup.triangle_patch) t = remap[std::size_t(t)];
    for (auto& p : soup.positions) p = placement.apply(p);
    return std::move(soup);
  }

 private:
  std::vector<std::string> names_;
  std::map<std::pair<std::int32_t, std::int32_t>, std::int32_t> ids_;
};

void check_box(const std::pair<Vec3, Vec3>& b, const std::string& m) {
  if (!b.first.allFinite() || !b.second.allFinite() || !(b.first.array() < b.second.array()).all())
    throw InvalidInput("box assembly: material '" + m + "' has a box with min >= max or non-finite corners");
}

// Revolves 2D segments about the z axis.
struct Segment2 {
  Vec2 a, b;
  std::int64_t key_a, key_b;  // 2D node identities
  Vec2 towards_lower;         // (r, z) direction into the lower label
  std::int32_t la, lb;
};

void revolve(const std::vector<Segment2>& segments, int n, PatchSink& sink) {
  if (n < 8) throw InvalidInput("revolution: segments must be >= 8");
  std::map<std::pair<std::int64_t, int>, std::int32_t> ids;
  auto point = [&](std::int64_t key, const Vec2& rz, int k) {
    k %= n;
    if (rz.x() == 0.0) k = 0;
    auto [it, inserted] = ids.emplace(std::pair{key, k}, 0);
    if (inserted) {
      const double t = 2.0 * M_PI * k / n;
      it->second = static_cast<std::int32_t>(sink.soup.positions.size());
      sink.soup.positions.emplace_back(rz.x() * std::cos(t), rz.x() * std::sin(t), rz.y());
    }
    return it->second;
  };
  for (const auto& s : segments)
    for (int k = 0; k < n; ++k) {
      const double tm = 2.0 * M_PI * (k + 0.5) / n;
      const Vec3 dir(s.towards_lower.x() * std::cos(tm), s.towards_lower.x() * std::sin(tm), s.towards_lower.y());
      const std::int32_t a0 = point(s.key_a, s.a, k), b0 = point(s.key_b, s.b, k);
      const std::int32_t a1 = point(s.key_a, s.a, k + 1), b1 = point(s.key_b, s.b, k + 1);
      sink.add(s.la, s.lb, a0, b0, b1, dir);
      sink.add(s.la, s.lb, a0, b1, a1, dir);
    }
}

}  // namespace

MeshSoup box_assembly_mesh(const BoxAssembly& assembly) {
  std::vector<std::string> mats;
  for (const auto& m : assembly.materials) mats.push_back(m.material);
  const std::vector<std::string> names = label_names(mats);
  std::array<std::vector<double>, 3> br;
  for (const auto& m : assembly.materials)
    for (const auto& b : m.boxes) {
      check_box(b, m.material);
      for (int a = 0; a < 3; ++a) {
        br[std::size_t(a)].push_back(b.first[a]);
        br[std::size_t(a)].push_back(b.second[a]);
      }
    }
  for (auto& v : br) v = unique_sorted(v);
  if (br[0].size() < 2) throw InvalidInput("box assembly: no boxes");
  auto label_at = [&](const Vec3& p) -> std::int32_t {
    auto inside = [&](const std::pair<Vec3, Vec3>& b) {
      return (p.array() > b.first.array()).all() && (p.array() < b.second.array()).all();
    };
    for (const auto& m : assembly.materials)
      if (m.material == "outside")
        for (const auto& b : m.boxes)
          if (inside(b)) return 0;
    std::int32_t l = 1;
    for (const auto& m : assembly.materials) {
      if (m.material == "outside") continue;
      for (const auto& b : m.boxes)
        if (inside(b)) return l;
      ++l;
    }
    return 0;
  };
  const std::array<int, 3> nc{static_cast<int>(br[0].size()) - 1, static_cast<int>(br[1].size()) - 1,
                              static_cast<int>(br[2].size()) - 1};
  std::vector<std::int32_t> cell(static_cast<std::size_t>(nc[0]) * static_cast<std::size_t>(nc[1]) * static_cast<std::size_t>(nc[2]));
  auto cidx = [&](int i, int j, int k) { return std::size_t(i) + std::size_t(nc[0]) * (std::size_t(j) + std::size_t(nc[1]) * std::size_t(k)); };
  for (int k = 0; k < nc[2]; ++k)
    for (int j = 0; j < nc[1]; ++j)
      for (int i = 0; i < nc[0]; ++i)
        cell[cidx(i, j, k)] = label_at(Vec3(0.5 * (br[0][std::size_t(i)] + br[0][std::size_t(i + 1)]),
                                            0.5 * (br[1][std::size_t(j)] + br[1][std::size_t(j + 1)]),
                                            0.5 * (br[2][std::size_t(k)] + br[2][std::size_t(k + 1)])));
  auto lab = [&](std::array<int, 3> c) -> std::int32_t {
    for (int a = 0; a < 3; ++a)
      if (c[std::size_t(a)] < 0 || c[std::size_t(a)] >= nc[std::size_t(a)]) return 0;
    return cell[cidx(c[0], c[1], c[2])];
  };
  PatchSink sink(names);
  std::map<std::array<int, 3>, std::int32_t> node_ids;
  auto node = [&](std::array<int, 3> n) {
    auto [it, inserted] = node_ids.emplace(n, 0);
    if (inserted) {
      it->second = static_cast<std::int32_t>(sink.soup.positions.size());
      sink.soup.positions.emplace_back(br[0][std::size_t(n[0])], br[1][std::size_t(n[1])], br[2][std::size_t(n[2])]);
    }
    return it->second;
  };
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int m = 0; m <= nc[std::size_t(a)]; ++m)
      for (int u = 0; u < nc[std::size_t(b)]; ++u)
        for (int v = 0; v < nc[std::size_t(c)]; ++v) {
          std::array<int, 3> lo{}, hi{};
          lo[std::size_t(a)] = m - 1, hi[std::size_t(a)] = m;
          lo[std::size_t(b)] = hi[std::size_t(b)] = u;
          lo[std::size_t(c)] = hi[std::size_t(c)] = v;
          const std::int32_t l0 = lab(lo), l1 = lab(hi);
          if (l0 == l1) continue;
          std::array<std::array<int, 3>, 4> q;
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int t = 0; t < 4; ++t) {
            q[std::size_t(t)][std::size_t(a)] = m;
            q[std::size_t(t)][std::size_t(b)] = u + du[t];
            q[std::size_t(t)][std::size_t(c)] = v + dv[t];
          }
          Vec3 dir = Vec3::Zero();
          dir[a] = l1 < l0 ? 1.0 : -1.0;
          const std::int32_t p0 = node(q[0]), p1 = node(q[1]), p2 = node(q[2]), p3 = node(q[3]);
          sink.add(l0, l1, p0, p1, p2, dir);
          sink.add(l0, l1, p0, p2, p3, dir);
        }
  }
  return sink.finish(assembly.placement);
}

ImplicitScene box_assembly_scene(const BoxAssembly& assembly) {
  std::vector<std::string> mats;
  std::vector<Solid> carve;
  for (const auto& m : assembly.materials) {
    mats.push_back(m.material);
    if (m.material == "outside")
      for (const auto& b : m.boxes) carve.push_back(make_box(b.first, b.second));
  }
  label_names(mats);
  ImplicitScene scene;
  for (const auto& m : assembly.materials) {
    if (m.material == "outside") continue;
    std::vector<Solid> boxes;
    for (const auto& b : m.boxes) {
      check_box(b, m.material);
      boxes.push_back(make_box(b.first, b.second));
    }
    if (boxes.empty()) throw InvalidInput("box assembly: material '" + m.material + "' has no box");
    Solid s = boxes.size() == 1 ? boxes.front() : make_union(std::move(boxes));
    if (!carve.empty()) {
      std::vector<Solid> parts{std::move(s)};
      parts.insert(parts.end(), carve.begin(), carve.end());
      s = make_difference(std::move(parts));
    }
    scene.materials.push_back({m.material, transformed(std::move(s), assembly.placement)});
  }
  return scene;
}

MeshSoup revolved_assembly_mesh(const RevolvedAssembly& assembly, int segments) {
  std::vector<std::string> mats;
  std::vector<double> rs, zs;
  for (const auto& m : assembly.materials) {
    if (m.material == "outside") throw InvalidInput("revolved assembly: 'outside' cannot be a material");
    mats.push_back(m.material);
    for (const auto& r : m.rects) {
      if (!(r[0] >= 0.0 && r[0] < r[1] && r[2] < r[3]))
        throw InvalidInput("revolved assembly: material '" + m.material + "' has a bad rectangle");
      rs.insert(rs.end(), {r[0], r[1]});
      zs.insert(zs.end(), {r[2], r[3]});
    }
  }
  const std::vector<std::string> names = label_names(mats);
  rs = unique_sorted(rs);
  zs = unique_sorted(zs);
  if (rs.size() < 2) throw InvalidInput("revolved assembly: no rectangles");
  const int nr = int(rs.size()) - 1, nz = int(zs.size()) - 1;
  auto label = [&](int i, int j) -> std::int32_t {
    if (i < 0 || j < 0 || i >= nr || j >= nz) return 0;
    const double r = 0.5 * (rs[std::size_t(i)] + rs[std::size_t(i + 1)]);
    const double z = 0.5 * (zs[std::size_t(j)] + zs[std::size_t(j + 1)]);
    std::int32_t l = 1;
    for (const auto& m : assembly.materials) {
      for (const auto& q : m.rects)
        if (r > q[0] && r < q[1] && z > q[2] && z < q[3]) return l;
      ++l;
    }
    return 0;
  };
  auto key = [&](int i, int j) { return std::int64_t(i) * 100000 + j; };
  std::vector<Segment2> segs;
  for (int i = 0; i <= nr; ++i)  // vertical segments at r = rs[i]
    for (int j = 0; j < nz; ++j) {
      if (i == 0 && rs[0] == 0.0) continue;
      const std::int32_t l0 = label(i - 1, j), l1 = label(i, j);
      if (l0 == l1) continue;
      segs.push_back({Vec2(rs[std::size_t(i)], zs[std::size_t(j)]), Vec2(rs[std::size_t(i)], zs[std::size_t(j + 1)]),
                      key(i, j), key(i, j + 1), Vec2(l1 < l0 ? 1.0 : -1.0, 0.0), l0, l1});
    }
  for (int j = 0; j <= nz; ++j)  // horizontal segments at z = zs[j]
    for (int i = 0; i < nr; ++i) {
      const std::int32_t l0 = label(i, j - 1), l1 = label(i, j);
      if (l0 == l1) continue;
      segs.push_back({Vec2(rs[std::size_t(i)], zs[std::size_t(j)]), Vec2(rs[std::size_t(i + 1)], zs[std::size_t(j)]),
                      key(i, j), key(i + 1, j), Vec2(0.0, l1 < l0 ? 1.0 : -1.0), l0, l1});
    }
  PatchSink sink(names);
  revolve(segs, segments, sink);
  return sink.finish(assembly.placement);
}

ImplicitScene revolved_assembly_scene(const RevolvedAssembly& assembly) {
  ImplicitScene scene;
  for (const auto& m : assembly.materials) {
    std::vector<Solid> parts;
    for (const auto& q : m.rects)
      parts.push_back(make_revolution({Vec2(q[0], q[2]), Vec2(q[1], q[2]), Vec2(q[1], q[3]), Vec2(q[0], q[3])}));
    if (parts.empty()) throw InvalidInput("revolved assembly: material '" + m.material + "' has no rectangle");
    Solid s = parts.size() == 1 ? parts.front() : make_union(std::move(parts));
    scene.materials.push_back({m.material, transformed(std::move(s), assembly.placement)});
  }
  scene.check();
  return scene;
}

MeshSoup revolution_mesh(const std::vector<Vec2>& profile, int segments, const std::string& material,
                         const Transform& placement) {
  make_revolution(profile);  // checks the profile
  double area2 = 0.0;
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = profile[i];
    const Vec2& b = profile[(i + 1) % n];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  const double orient = area2 > 0.0 ? 1.0 : -1.0;
  std::vector<Segment2> segs;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = profile[i];
    const Vec2& b = profile[(i + 1) % n];
    if (a.x() == 0.0 && b.x() == 0.0) continue;
    const Vec2 e = b - a;
    segs.push_back({a, b, std::int64_t(i), std::int64_t((i + 1) % n), orient * Vec2(e.y(), -e.x()), 1, 0});
  }
  PatchSink sink(label_names({material}));
  revolve(segs, segments, sink);
  return sink.finish(placement);
}

std::vector<Vec2> arc_points(const Vec2& center, double radius, double a0, double a1, int n) {
  std::vector<Vec2> pts;
  for (int i = 0; i <= n; ++i) {
    const double t = a0 + (a1 - a0) * i / n;
    pts.emplace_back(center.x() + radius * std::cos(t), center.y() + radius * std::sin(t));
  }
  return pts;
}

MeshSoup scaling_model(const ImplicitScene& scene, std::size_t target_triangles, int* resolution_used) {
  const Bounds b = scene_bounds(scene);
  if (b.empty()) throw InvalidInput("scaling_model: the scene is unbounded");
  MultiMaterialOptions opt;
  opt.label_function = [&](const Vec3& p) { return scene.label_at(p); };
  auto sample = [&](int res) {
    return extract_multi_material(sample_scene_labels(scene, grid_for_bounds(b.min, b.max, res)), opt);
  };
  const std::size_t trial = std::max<std::size_t>(sample(32).triangles.size(), 1);
  const int res = std::max(8, static_cast<int>(std::lround(32.0 * std::sqrt(double(target_triangles) / double(trial)))));
  if (resolution_used) *resolution_used = res;
  return sample(res);
}

namespace {

BundledModel from_boxes(const std::string& name, const std::string& description, const BoxAssembly& a) {
  return BundledModel{name, description, box_assembly_scene(a), box_assembly_mesh(a)};
}

BundledModel from_rings(const std::string& name, const std::string& description, const RevolvedAssembly& a,
                        int segments) {
  return BundledModel{name, description, revolved_assembly_scene(a), revolved_assembly_mesh(a, segments)};
}

using Box = std::pair<Vec3, Vec3>;
Box box(double x0, double y0, double z0, double x1, double y1, double z1) { return {Vec3(x0, y0, z0), Vec3(x1, y1, z1)}; }

Transform turn(const Vec3& axis, double deg, const Vec3& shift = Vec3::Zero()) {
  return Transform::rotation_deg(axis, deg).then(Transform::translate(shift));
}

}  // namespace

std::vector<BundledModel> bundled_models() {
  std::vector<BundledModel> out;
  {  // default: a two-material block with a bar of a third material across the interface
    BoxAssembly a;
    a.materials = {{"bar", {box(0.6, 0.2, 0.15, 1.4, 0.4, 0.35)}},
                   {"steel", {box(0.0, 0.0, 0.0, 1.0, 0.6, 0.5)}},
                   {"aluminium", {box(1.0, 0.0, 0.0, 2.0, 0.6, 0.5)}}};
    a.placement = turn(Vec3(0.3, 0.2, 1.0), 14.0);
    out.push_back(from_boxes("default",
                             "Two-material block (steel | aluminium) with an embedded bar of a third material "
                             "crossing the interface; slightly rotated. Triple lines where the bar meets the "
                             "interface and where the interface meets the outside.",
                             a));
  }
  {
    BoxAssembly a;
    a.materials = {{"steel", {box(-0.5, -0.5, -0.5, 0.5, 0.5, 0.5)}}};
    a.placement = turn(Vec3(1.0, 2.0, 3.0), 27.0).then(Transform::rotation_deg(Vec3(1.0, -1.0, 0.0), 11.0));
    out.push_back(from_boxes("rotated_cube", "Unit cube rotated so that no face or edge is aligned with the grid.", a));
  }
  {
    RevolvedAssembly a;
    a.materials = {{"steel", {{0.0, 0.4, -0.8, 0.8}}}};
    out.push_back(from_rings("cylinder", "Cylinder r = 0.4, h = 1.6 along z (Fig. 7 and 8): two circular sharp edges.",
                             a, 256));
  }
  {  // forming plate: plate with pockets, bosses and through holes (Fig. 12)
    BoxAssembly a;
    a.materials = {{"outside",
                    {box(0.15, 0.15, 0.12, 0.75, 0.55, 0.3), box(1.25, 0.15, 0.12, 1.85, 0.55, 0.3),
                     box(0.3, 0.8, -0.1, 0.45, 0.95, 0.3), box(1.55, 0.8, -0.1, 1.7, 0.95, 0.3),
                     box(0.95, 0.2, -0.1, 1.05, 0.5, 0.3)}},
                   {"steel",
                    {box(0.0, 0.0, 0.0, 2.0, 1.2, 0.25), box(0.7, 0.75, 0.25, 1.3, 1.0, 0.45),
                     box(0.25, 0.25, 0.25, 0.45, 0.45, 0.4)}}};
    a.placement = turn(Vec3(0.1, 0.2, 1.0), 20.0);
    out.push_back(from_boxes("forming_plate",
                             "Forming plate (Model IV, Fig. 12): a plate with two pockets, two bosses (one inside a "
                             "pocket) and three through holes; rotated 20 degrees.",
                             a));
  }
  {  // freeform body of revolution with curved sharp edges
    std::vector<Vec2> prof{Vec2(0.0, 0.0)};
    const int n = 48;
    for (int i = 0; i <= n; ++i) {
      const double z = 1.1 * i / n;
      prof.emplace_back(0.4 + 0.12 * std::cos(2.0 * M_PI * z / 1.1) + 0.05 * std::sin(5.0 * M_PI * z / 1.1), z);
    }
    prof.emplace_back(0.0, 1.1);
    const Transform place = turn(Vec3(1.0, 0.3, 0.0), 20.0);
    ImplicitScene scene;
    scene.materials.push_back({"steel", transformed(make_revolution(prof), place)});
    out.push_back(BundledModel{"freeform",
                               "Freeform body of revolution (waisted, wavy profile) with two curved sharp edges "
                               "where it meets its flat ends; tilted 20 degrees.",
                               scene, revolution_mesh(prof, 128, "steel", place)});
  }
  {  // two close parallel features: grooves 2.6 cells apart at 64^3
    BoxAssembly a;
    a.materials = {{"outside", {box(0.9, -0.1, 0.35, 0.97, 1.1, 0.6), box(1.05, -0.1, 0.35, 1.12, 1.1, 0.6)}},
                   {"steel", {box(0.0, 0.0, 0.0, 2.0, 1.0, 0.5)}}};
    a.placement = turn(Vec3(0.0, 0.0, 1.0), 9.0);
    out.push_back(from_boxes("two_grooves",
                             "Block with two parallel grooves 0.07 wide, 0.15 deep, 0.08 apart (2.6 cells at "
                             "64^3): close features that must stay isolated (Fig. 3).",
                             a));
  }
  {
    BoxAssembly a;
    a.materials = {{"steel", {box(0.0, 0.0, 0.0, 1.0, 1.0, 0.4), box(0.0, 0.0, 0.4, 0.4, 1.0, 1.0)}}};
    a.placement = turn(Vec3(0.2, 1.0, 0.1), 17.0);
    out.push_back(from_boxes("concave_corner", "L-shaped block: a concave edge between two convex ones; rotated.", a));
  }
  {  // rod of two materials with a collar of a third over the interface
    RevolvedAssembly a;
    a.materials = {{"collar", {{0.35, 0.48, 0.55, 1.05}}},
                   {"steel", {{0.0, 0.35, 0.0, 0.8}}},
                   {"brass", {{0.0, 0.35, 0.8, 1.6}}}};
    a.placement = turn(Vec3(1.0, 0.0, 0.0), 90.0).then(Transform::rotation_deg(Vec3(0.0, 0.0, 1.0), 25.0));
    out.push_back(from_rings("mm_collar_rod",
                             "Rod of two materials (steel | brass) with a collar of a third over the interface "
                             "(Model II style): three materials meet on the circle r = 0.35, z = 0.8.",
                             a, 192));
  }
  {  // three-layer sandwich with an inclusion through the middle layer
    BoxAssembly a;
    a.materials = {{"inclusion", {box(0.7, 0.3, 0.08, 1.3, 0.7, 0.37)}},
                   {"bottom", {box(0.0, 0.0, 0.0, 2.0, 1.0, 0.15)}},
                   {"core", {box(0.0, 0.0, 0.15, 2.0, 1.0, 0.3)}},
                   {"top", {box(0.0, 0.0, 0.3, 2.0, 1.0, 0.45)}}};
    a.placement = turn(Vec3(0.2, 0.3, 1.0), 12.0);
    out.push_back(from_boxes("mm_sandwich",
                             "Three-layer sandwich with an inclusion crossing both interfaces (Model III style): "
                             "four materials, triple lines and quadruple points.",
                             a));
  }
  {  // L-bracket of two materials on a base plate
    BoxAssembly a;
    a.materials = {{"base", {box(0.0, 0.0, 0.0, 2.0, 1.0, 0.2)}},
                   {"aluminium", {box(0.4, 0.3, 0.2, 1.6, 0.7, 0.35)}},
                   {"steel", {box(0.4, 0.3, 0.35, 0.6, 0.7, 1.0)}}};
    a.placement = turn(Vec3(0.4, 0.1, 1.0), 31.0);
    out.push_back(from_boxes("mm_l_bracket",
                             "L-bracket made of two materials (horizontal leg aluminium, vertical leg steel) on a "
                             "base plate: three materials meet along the bracket's foot.",
                             a));
  }
  {  // stepped shaft: three stacked rings, each a different material
    RevolvedAssembly a;
    a.materials = {{"core", {{0.0, 0.2, 0.0, 1.6}}},
                   {"sleeve", {{0.2, 0.45, 0.3, 0.9}}},
                   {"ring", {{0.2, 0.38, 0.9, 1.3}}}};
    a.placement = turn(Vec3(0.15, 1.0, 0.1), 78.0);
    out.push_back(from_rings("mm_stepped_shaft",
                             "Shaft (core) through a sleeve and a ring of two other materials: three materials meet "
                             "on circles, with sharp concave and convex circular edges.",
                             a, 192));
  }
  return out;
}

}  // namespace whet
