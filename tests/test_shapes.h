#pragma once
// Small soups generated in code for the tests: closed cubes, a two-material cube with an
// inner wall, a book of three pages, a bow-tie, an open disk and a torus.
#include <cmath>
#include <map>
#include <numbers>
#include <string>

#include "kernel/mesh_soup.h"

namespace whet::test {

/// Adds point (i,j,k) * scale of an integer lattice once; returns its index.
class LatticePoints {
 public:
  LatticePoints(MeshSoup& soup, double scale) : soup_(soup), scale_(scale) {}
  std::int32_t operator()(int i, int j, int k) {
    auto [it, inserted] = ids_.emplace(std::array<int, 3>{i, j, k}, 0);
    if (inserted) {
      it->second = static_cast<std::int32_t>(soup_.positions.size());
      soup_.positions.emplace_back(i * scale_, j * scale_, k * scale_);
    }
    return it->second;
  }

 private:
  MeshSoup& soup_;
  double scale_;
  std::map<std::array<int, 3>, std::int32_t> ids_;
};

/// Adds the quad a,b,c,d (CCW) as two triangles with label `label` (-1: unlabelled).
inline void add_quad(MeshSoup& s, std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d,
                     std::int32_t label = -1) {
  s.triangles.push_back({a, b, c});
  s.triangles.push_back({a, c, d});
  if (label >= 0) {
    s.triangle_patch.push_back(label);
    s.triangle_patch.push_back(label);
  }
}

/// The faces of the box [0,nx]x[0,ny]x[0,nz] (lattice units scaled by `scale`), each unit
/// square split in two triangles, outward normals. `label_of(x_center)` gives the label of
/// a face from the x of its centre (in lattice units), or -1 for no labels.
template <class LabelFn>
void add_box_faces(MeshSoup& s, LatticePoints& P, int nx, int ny, int nz, LabelFn label_of) {
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      add_quad(s, P(i, j, 0), P(i, j + 1, 0), P(i + 1, j + 1, 0), P(i + 1, j, 0), label_of(i + 0.5));
      add_quad(s, P(i, j, nz), P(i + 1, j, nz), P(i + 1, j + 1, nz), P(i, j + 1, nz), label_of(i + 0.5));
    }
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      add_quad(s, P(i, 0, k), P(i + 1, 0, k), P(i + 1, 0, k + 1), P(i, 0, k + 1), label_of(i + 0.5));
      add_quad(s, P(i, ny, k), P(i, ny, k + 1), P(i + 1, ny, k + 1), P(i + 1, ny, k), label_of(i + 0.5));
    }
  for (int j = 0; j < ny; ++j)
    for (int k = 0; k < nz; ++k) {
      add_quad(s, P(0, j, k), P(0, j, k + 1), P(0, j + 1, k + 1), P(0, j + 1, k), label_of(0.0));
      add_quad(s, P(nx, j, k), P(nx, j + 1, k), P(nx, j + 1, k + 1), P(nx, j, k + 1), label_of(nx));
    }
}

/// A closed cube of side 1 with n x n squares per face, outward normals, unlabelled.
inline MeshSoup cube_soup(int n = 1) {
  MeshSoup s;
  LatticePoints P(s, 1.0 / n);
  add_box_faces(s, P, n, n, n, [](double) { return -1; });
  return s;
}

/// A 2 x 1 x 1 box of two materials A (x < 1) and B (x > 1) with the wall x = 1 between
/// them: three patches ("A|outside", "B|outside", "A|B") meeting along the loop x = 1.
inline MeshSoup two_material_cube_soup(int n = 2) {
  MeshSoup s;
  s.patches = {PatchInfo{"A|outside", "outside", "A"}, PatchInfo{"B|outside", "outside", "B"},
               PatchInfo{"A|B", "B", "A"}};
  LatticePoints P(s, 1.0 / n);
  add_box_faces(s, P, 2 * n, n, n, [n](double x) { return x < n ? 0 : 1; });
  for (int j = 0; j < n; ++j)
    for (int k = 0; k < n; ++k)  // the wall, normal +x (towards B)
      add_quad(s, P(n, j, k), P(n, j + 1, k), P(n, j + 1, k + 1), P(n, j, k + 1), 2);
  return s;
}

/// Three quads (two triangles each) sharing the edge (0,0,0)-(0,0,1): a book of 3 pages.
inline MeshSoup book_soup() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {0, 0, 1}};
  for (int page = 0; page < 3; ++page) {
    const double a = 2.0 * std::numbers::pi * page / 3.0;
    const auto i = static_cast<std::int32_t>(s.positions.size());
    s.positions.emplace_back(std::cos(a), std::sin(a), 0.0);
    s.positions.emplace_back(std::cos(a), std::sin(a), 1.0);
    add_quad(s, 0, i, i + 1, 1);
  }
  return s;
}

/// Two triangles that share only one point.
inline MeshSoup bowtie_soup() {
  MeshSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}};
  s.triangles = {{0, 1, 2}, {0, 3, 4}};
  return s;
}

/// A flat disk of `rings` rings and `sectors` sectors around a centre point.
inline MeshSoup disk_soup(int rings = 3, int sectors = 8) {
  MeshSoup s;
  s.positions.emplace_back(0, 0, 0);
  for (int r = 1; r <= rings; ++r)
    for (int k = 0; k < sectors; ++k) {
      const double a = 2.0 * std::numbers::pi * k / sectors;
      s.positions.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
  auto id = [&](int r, int k) { return r == 0 ? 0 : 1 + (r - 1) * sectors + (k % sectors); };
  for (int k = 0; k < sectors; ++k) s.triangles.push_back({0, id(1, k), id(1, k + 1)});
  for (int r = 1; r < rings; ++r)
    for (int k = 0; k < sectors; ++k)
      add_quad(s, id(r, k), id(r + 1, k), id(r + 1, k + 1), id(r, k + 1));
  return s;
}

/// A torus with radii R > r, n x m quads, outward normals (genus 1).
inline MeshSoup torus_soup(int n = 12, int m = 8, double R = 2.0, double r = 0.7) {
  MeshSoup s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2.0 * std::numbers::pi * i / n, v = 2.0 * std::numbers::pi * j / m;
      s.positions.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                               r * std::sin(v));
    }
  auto id = [&](int i, int j) { return (i % n) * m + (j % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) add_quad(s, id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
  return s;
}

/// The square [-2,2]^2 at z = 0 in unit quads (two triangles each, CCW seen from +z) with
/// the triangle (0,0)-(1,0)-(1,1) left out: a hole for the collapse-guard tests.
inline void add_grid_with_cut_triangle(MeshSoup& s, LatticePoints& P) {
  for (int i = -2; i < 2; ++i)
    for (int j = -2; j < 2; ++j) {
      const auto a = P(i, j, 0), b = P(i + 1, j, 0), c = P(i + 1, j + 1, 0), d = P(i, j + 1, 0);
      if (!(i == 0 && j == 0)) s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
}

/// Patch 0: add_grid_with_cut_triangle's holed grid. Patch 1: one upright triangle on the
/// point (0,0,0) whose trace on z = 0 runs from there to (0.7, 0.56) inside the hole: it has
/// only that point in common with patch 0 (the shared-point crossing tests' fin).
inline MeshSoup grid_and_upright_triangle() {
  MeshSoup s;
  LatticePoints P(s, 1.0);
  add_grid_with_cut_triangle(s, P);
  s.triangle_patch.assign(s.triangles.size(), 0);
  const auto n = static_cast<std::int32_t>(s.positions.size());
  s.positions.emplace_back(0.7, 0.56, 1.0);
  s.positions.emplace_back(0.7, 0.56, -1.0);
  s.triangles.push_back({P(0, 0, 0), n, n + 1});
  s.triangle_patch.push_back(1);
  s.patches = {PatchInfo{"grid", "outside", "a"}, PatchInfo{"fin", "a", "b"}};
  return s;
}

}  // namespace whet::test
