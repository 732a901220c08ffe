#include "recover/corner_unit_refit.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>

#include "kernel/faces_around.h"
#include "recover/bilateral_filter.h"

namespace whet {
namespace {

double cos_deg(double d) { return std::cos(d * std::numbers::pi / 180.0); }

struct Face {
  Vec3 n = Vec3::Zero();  // near fit: the weighted mean normal
  Vec3 c = Vec3::Zero();  // weighted centroid
  double w = 0.0;
  std::vector<std::int32_t> members;
};

// Greedy clustering by normal (kc19's corner clamp): the heaviest free unit seeds a face,
// whose mean normal is refined twice over the free units within the cone.
std::vector<Face> cluster_faces(std::span<const HermiteUnit> all, std::span<const std::int32_t> idx,
                                std::span<const double> w, double cone_cos) {
  std::vector<char> used(idx.size(), 0);
  std::vector<Face> faces;
  const auto unit = [&](std::size_t i) -> const HermiteUnit& { return all[static_cast<std::size_t>(idx[i])]; };
  for (;;) {
    std::size_t best = idx.size();
    for (std::size_t i = 0; i < idx.size(); ++i)
      if (!used[i] && w[i] > 0 && (best == idx.size() || w[i] > w[best])) best = i;
    if (best == idx.size()) break;
    Vec3 n0 = unit(best).normal;
    for (int it = 0; it < 2; ++it) {
      Vec3 s = Vec3::Zero();
      for (std::size_t i = 0; i < idx.size(); ++i)
        if (!used[i] && w[i] > 0 && unit(i).normal.dot(n0) >= cone_cos) s += w[i] * unit(i).normal;
      if (s.norm() > 0) n0 = s.normalized();
    }
    Face f;
    f.n = n0;
    for (std::size_t i = 0; i < idx.size(); ++i)
      if (!used[i] && w[i] > 0 && unit(i).normal.dot(n0) >= cone_cos) {
        used[i] = 1;
        f.w += w[i];
        f.c += w[i] * unit(i).center;
        f.members.push_back(idx[i]);
      }
    used[best] = 1;  // the refined cone may have left its seed out
    if (f.w > 0) {
      f.c /= f.w;
      faces.push_back(std::move(f));
    }
  }
  return faces;
}

bool spans_corner(const std::vector<Face>& faces, double det) {
  for (std::size_t a = 0; a < faces.size(); ++a)
    for (std::size_t b = a + 1; b < faces.size(); ++b)
      for (std::size_t c = b + 1; c < faces.size(); ++c)
        if (std::abs(faces[a].n.dot(faces[b].n.cross(faces[c].n))) >= det) return true;
  return false;
}

// True when no three faces that cluster_faces can make from the units of `idx` (those with
// a normal: a superset of the weighted ones, which only loosens the bound) can reach
// |n1 . (n2 x n3)| >= det: a cheap, exact pre-test (most sharp points lie on an edge, whose
// normals keep near one great circle; 71 % of the benchmark model's are skipped). With m the
// unit normal of the plane the units' normals are nearest (least squares) and
// delta = max |m . u|: a face normal is a normalised sum of units within the cone of a unit
// vector (the seed or the previous mean), so |m . n| <= delta / cone_cos; and writing
// n_i = p_i + z_i m (p_i in the plane, |p_i| <= 1), det(p1, p2, p3) = 0 and every term with
// m twice vanishes, so |n1 . (n2 x n3)| <= |z1| + |z2| + |z3|.
bool cannot_span_corner(std::span<const HermiteUnit> all, std::span<const std::int32_t> idx,
                        double cone_cos, double det) {
  if (!(cone_cos > 0.0)) return false;  // a cone of 90 degrees or more: no bound
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const std::int32_t i : idx) {
    const Vec3& n = all[static_cast<std::size_t>(i)].normal;
    scatter.noalias() += n * n.transpose();  // a unit without a normal adds nothing
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(scatter);
  const Vec3 m = es.eigenvectors().col(0).normalized();  // any unit m gives a valid bound
  if (!m.allFinite()) return false;
  double delta = 0.0;
  for (const std::int32_t i : idx) delta = std::max(delta, std::abs(m.dot(all[static_cast<std::size_t>(i)].normal)));
  return 3.0 * delta / cone_cos < det * (1.0 - 1e-9);  // margin for the rounding of both sides
}

// The flat part of a far ring (CornerUnitRefitOptions::offset_flat_share): the ring's units
// within the cone of the part's own area-weighted mean normal, found by three passes seeded
// at the whole ring's fit `seed` (another face's blend at the ring's edge pulls the whole
// fit off the face; a pass with the part's own normal leaves it out). A ring flat within
// the cone of `seed` is its own flat part: the first pass takes every unit, and the later
// ones the same.
struct FlatPart {
  Vec3 n = Vec3::Zero();  // unit normal (the last pass's mean)
  Vec3 c = Vec3::Zero();  // area-weighted centroid
  double area = 0.0;
  int count = 0;
};

template <class InRing>
FlatPart flat_part(std::span<const HermiteUnit> all, std::span<const std::int32_t> far, const InRing& in_ring,
                   const Vec3& seed, double cone_cos) {
  FlatPart part;
  Vec3 axis = seed;
  for (int pass = 0; pass < 3; ++pass) {
    Vec3 sn = Vec3::Zero(), sc = Vec3::Zero();
    double sa = 0.0;
    int count = 0;
    for (const std::int32_t i : far) {
      const HermiteUnit& u = all[static_cast<std::size_t>(i)];
      if (!in_ring(u) || u.normal.dot(axis) < cone_cos) continue;
      sn += u.area * u.normal;
      sc += u.area * u.center;
      sa += u.area;
      ++count;
    }
    if (!(sn.norm() > 0) || !(sa > 0)) break;
    axis = sn.normalized();
    part = {axis, sc / sa, sa, count};
  }
  return part;
}

}  // namespace

HermiteCollection corner_unit_refit(const PatchComplex& complex, std::span<const char> sharp_point,
                                    const HermiteCollection& field,
                                    const CornerUnitRefitOptions& o,
                                    CornerUnitRefitReport* report) {
  const double s = o.sigma_c;
  const std::span<const HermiteUnit> all = field.units();
  std::vector<HermiteUnit> units(all.begin(), all.end());
  CornerUnitRefitReport rep;
  if (!(s > 0.0) || !(o.tilt_deg > 0.0)) {
    if (report) *report = rep;
    return HermiteCollection(std::move(units), 2.0 * std::max(s, 1e-12));
  }
  const double cone_cos = cos_deg(o.cluster_deg), far_cos = cos_deg(o.far_deg), tilt_cos = cos_deg(o.tilt_deg);
  // The corners of isolated faces (inverted triangles the builder cut off into patches of
  // their own; held, recover/isolated_face_hold.h): no corner within the far ring of one
  // is refitted (the hostile duplicated + inverted box: a refit beside one moved round 1's
  // sharpening, and EdgeCollapse left a triangle turned over against the box next to it).
  std::vector<Vec3> isolated;
  if (o.clear_of_isolated)
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      for (FaceId f = 0; f < m.faces_size(); ++f)
        if (!m.is_deleted_face(f) && is_isolated_face(m, f))
          for (const PointId q : m.face_points(f)) isolated.push_back(complex.position(q));
    }
  const double clear2 = o.far_rel * s * o.far_rel * s;
  std::vector<Vec3> nsum(units.size(), Vec3::Zero());
  // The offsets (CornerUnitRefitOptions::offset_rel): the sum and count of each unit's moves
  // onto a flat far ring's plane (the mean when several corners move one unit).
  std::vector<Vec3> csum(units.size(), Vec3::Zero());
  std::vector<int> ccount(units.size(), 0);
  const double flat_cos = cos_deg(o.offset_flat_deg), cap = o.offset_rel * s;
  std::vector<std::int32_t> near, far;
  std::vector<double> w;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (static_cast<std::size_t>(p) >= sharp_point.size() || !sharp_point[static_cast<std::size_t>(p)]) continue;
    const PointKind k = complex.kind(p);
    if (k == PointKind::Unused || k == PointKind::Boundary) continue;
    const Vec3 v = complex.position(p);
    if (std::any_of(isolated.begin(), isolated.end(), [&](const Vec3& x) { return (x - v).squaredNorm() < clear2; }))
      continue;
    const std::vector<PatchId> sup = support_patches(complex, p);
    near.clear();
    field.gather_indices(v, 2.0 * s, sup, near);
    if (cannot_span_corner(all, near, cone_cos, o.corner_det)) continue;  // an edge, not a corner
    w.assign(near.size(), 0.0);
    double wt = 0.0;
    for (std::size_t i = 0; i < near.size(); ++i) {  // a_f W_c, as Eq. 4 weighs the support
      const HermiteUnit& u = all[static_cast<std::size_t>(near[i])];
      if (u.normal.isZero(0.0)) continue;
      w[i] = u.area * std::exp(-(u.center - v).squaredNorm() / (2 * s * s));
      wt += w[i];
    }
    if (!(wt > 0)) continue;
    std::vector<Face> faces = cluster_faces(all, near, w, cone_cos);
    std::erase_if(faces, [&](const Face& f) { return f.w < o.min_share * wt; });
    if (!spans_corner(faces, o.corner_det)) continue;
    ++rep.corners;
    far.clear();
    field.gather_indices(v, o.far_rel * s, sup, far);
    for (const Face& f : faces) {
      const double d = f.n.dot(f.c);
      // the far ring of face f: units 2 .. far_rel sigma_c out, near f's normal and plane
      const auto in_far_ring = [&](const HermiteUnit& u) {
        if (u.normal.isZero(0.0) || (u.center - v).squaredNorm() < 4.0 * s * s) return false;
        return !(u.normal.dot(f.n) < far_cos || std::abs(f.n.dot(u.center) - d) > o.far_band_rel * s);
      };
      Vec3 sn = Vec3::Zero(), sc = Vec3::Zero();
      double sa = 0.0;
      int count = 0;
      for (const std::int32_t i : far) {
        const HermiteUnit& u = all[static_cast<std::size_t>(i)];
        if (!in_far_ring(u)) continue;
        sn += u.area * u.normal;
        sc += u.area * u.center;
        sa += u.area;
        ++count;
      }
      if (count < o.far_min_units || !(sn.norm() > 0)) continue;
      const Vec3 nf = sn.normalized();
      if (!(nf.dot(f.n) < tilt_cos)) continue;  // near and far agree: leave the face alone
      ++rep.faces;
      for (const std::int32_t i : f.members) nsum[static_cast<std::size_t>(i)] += nf;
      if (!(cap > 0.0) || !(sa > 0.0)) continue;
      if (count < o.offset_min_far_units) continue;  // a narrow face: its ring is a strip
      // A wide far ring whose flat part (units within offset_flat_deg of that part's own
      // fit) carries at least offset_flat_share of its area also gives the face's place:
      // the near units, sagging with the rounded blend, move along the flat part's normal
      // onto its plane (through its area-weighted centroid), each by at most offset_rel
      // sigma_c. Not a curved face, whose ring is no plane, nor a narrow one such as a thin
      // rib's end, whose ring is a strip beside the corner.
      const FlatPart flat = flat_part(all, far, in_far_ring, nf, flat_cos);
      if (!(flat.area >= o.offset_flat_share * sa) || flat.count < o.offset_min_far_units) continue;
      // A flat part short of the whole ring whose centroid lies near the ring's inner edge
      // is a band beside the corner: its plane's tilt along the radius is ill-determined, and
      // the near units put onto it inherit the tilt (sweep rd48 concave_corner: a band at
      // 2.1-2.3 sigma_c, 6 degrees off the truth, and two triangles turned over).
      const bool partial = flat.count < count;
      const double min_dist = o.offset_flat_min_dist_rel * s;
      if (partial && (flat.c - v).squaredNorm() < min_dist * min_dist) continue;
      ++rep.offset_faces;
      if (partial) ++rep.offset_partial;
      for (const std::int32_t i : f.members) {
        const double off = std::clamp(flat.n.dot(all[static_cast<std::size_t>(i)].center - flat.c), -cap, cap);
        if (off == 0.0) continue;
        csum[static_cast<std::size_t>(i)] -= off * flat.n;
        ++ccount[static_cast<std::size_t>(i)];
      }
    }
  }
  for (std::size_t i = 0; i < units.size(); ++i) {
    if (ccount[i] > 0) {
      units[i].center += csum[i] / ccount[i];
      ++rep.offset_units;
    }
    if (!(nsum[i].norm() > 0)) continue;
    units[i].normal = nsum[i].normalized();
    ++rep.units;
  }
  if (report) *report = rep;
  return HermiteCollection(std::move(units), 2.0 * s);
}

}  // namespace whet
