#include "kernel/cell_relaxation.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "kernel/errors.h"

namespace whet {

namespace {

// Groups of positions with exactly equal coordinates (so an unwelded soup relaxes as one
// surface). Returns the group of every position and the number of groups.
std::vector<std::int32_t> exact_groups(const std::vector<Vec3>& pos, std::int32_t& count) {
  std::vector<std::int32_t> sorted(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) sorted[i] = std::int32_t(i);
  std::sort(sorted.begin(), sorted.end(), [&](std::int32_t a, std::int32_t b) {
    const Vec3 &p = pos[std::size_t(a)], &q = pos[std::size_t(b)];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  });
  std::vector<std::int32_t> group(pos.size(), -1);
  count = 0;
  for (std::size_t m = 0; m < sorted.size(); ++m) {
    const auto s = std::size_t(sorted[m]);
    if (m > 0 && pos[s] == pos[std::size_t(sorted[m - 1])])
      group[s] = group[std::size_t(sorted[m - 1])];
    else
      group[s] = count++;
  }
  return group;
}

}  // namespace

void relax_in_cells(MeshSoup& mesh, const GridSpec& grid, int iterations) {
  check_grid_spec(grid, "relax_in_cells: grid");
  if (iterations < 0) throw InvalidInput("relax_in_cells: iterations must be >= 0");
  const std::size_t np = mesh.positions.size();
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    for (std::int32_t v : mesh.triangles[f])
      if (v < 0 || std::size_t(v) >= np)
        throw InvalidInput("relax_in_cells: triangle " + std::to_string(f) + " has vertex index " +
                           std::to_string(v) + " out of range");
  if (mesh.labelled() && mesh.triangle_patch.size() != mesh.triangles.size())
    throw InvalidInput("relax_in_cells: triangle_patch has " + std::to_string(mesh.triangle_patch.size()) +
                       " labels for " + std::to_string(mesh.triangles.size()) + " triangles");
  if (iterations == 0 || mesh.triangles.empty()) return;
  for (std::size_t i = 0; i < np; ++i)
    if (!mesh.positions[i].allFinite())
      throw InvalidInput("relax_in_cells: position " + std::to_string(i) + " is not finite");

  std::int32_t ng = 0;
  const std::vector<std::int32_t> group = exact_groups(mesh.positions, ng);
  const std::size_t groups = std::size_t(ng);
  std::vector<Vec3> pos(groups), box_lo(groups), box_hi(groups);
  for (std::size_t i = 0; i < np; ++i) pos[std::size_t(group[i])] = mesh.positions[i];
  // The clamp box: the union of the cells that contain the original position.
  const double h = grid.spacing;
  for (std::size_t g = 0; g < pos.size(); ++g)
    for (int a = 0; a < 3; ++a) {
      const double x = (pos[g][a] - grid.origin[a]) / h;
      const double r = std::round(x);
      double lo, hi;
      if (std::abs(x - r) <= 1e-7) {
        lo = r - 1.0;
        hi = r + 1.0;
      } else {
        lo = std::floor(x);
        hi = lo + 1.0;
      }
      box_lo[g][a] = grid.origin[a] + lo * h;
      box_hi[g][a] = grid.origin[a] + hi * h;
    }

  // Undirected edges (between groups) with the number of triangles and whether their
  // triangles carry different labels.
  struct EdgeUse {
    std::int32_t a, b, label;
  };
  std::vector<EdgeUse> uses;
  uses.reserve(mesh.triangles.size() * 3);
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Tri& t = mesh.triangles[f];
    const std::int32_t label = mesh.labelled() ? mesh.triangle_patch[f] : 0;
    for (int c = 0; c < 3; ++c) {
      std::int32_t a = group[std::size_t(t[std::size_t(c)])], b = group[std::size_t(t[std::size_t((c + 1) % 3)])];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      uses.push_back({a, b, label});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.label < y.label;
  });
  std::vector<std::vector<std::int32_t>> all_nb(pos.size()), feature_nb(pos.size());
  for (std::size_t m = 0; m < uses.size();) {
    std::size_t e = m;
    bool mixed = false;
    while (e < uses.size() && uses[e].a == uses[m].a && uses[e].b == uses[m].b) {
      mixed = mixed || uses[e].label != uses[m].label;
      ++e;
    }
    const std::int32_t a = uses[m].a, b = uses[m].b;
    const bool feature = (e - m) != 2 || mixed;  // boundary, non-manifold or patch border
    all_nb[std::size_t(a)].push_back(b);
    all_nb[std::size_t(b)].push_back(a);
    if (feature) {
      feature_nb[std::size_t(a)].push_back(b);
      feature_nb[std::size_t(b)].push_back(a);
    }
    m = e;
  }
  // Which neighbours each group averages: all of them (surface vertex), its two curve
  // neighbours (on a feature curve), none (a corner or curve end: fixed).
  std::vector<const std::vector<std::int32_t>*> use(pos.size(), nullptr);
  for (std::size_t g = 0; g < pos.size(); ++g) {
    if (feature_nb[g].empty())
      use[g] = all_nb[g].empty() ? nullptr : &all_nb[g];
    else if (feature_nb[g].size() == 2)
      use[g] = &feature_nb[g];
  }
  std::vector<Vec3> next(pos.size());
  for (int it = 0; it < iterations; ++it) {
    for (std::size_t g = 0; g < pos.size(); ++g) {
      if (!use[g]) {
        next[g] = pos[g];
        continue;
      }
      Vec3 avg = Vec3::Zero();
      for (std::int32_t n : *use[g]) avg += pos[std::size_t(n)];
      avg /= double(use[g]->size());
      const Vec3 moved = pos[g] + 0.5 * (avg - pos[g]);
      next[g] = moved.cwiseMax(box_lo[g]).cwiseMin(box_hi[g]);
    }
    std::swap(pos, next);
  }
  for (std::size_t i = 0; i < np; ++i) mesh.positions[i] = pos[std::size_t(group[i])];
}

}  // namespace whet
