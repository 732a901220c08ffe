#include "recover/rim_far_planes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <string>

#include <Eigen/Eigenvalues>

#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/measures.h"
#include "recover/edge_collapse_keel.h"
#include "recover/hermite.h"

namespace whet {

namespace {

void check_options(const RimFarPlaneOptions& o) {
  auto fail = [](const std::string& what) { throw InvalidInput("move_rims_to_far_planes: " + what); };
  if (!(o.mean_edge > 0.0) || !std::isfinite(o.mean_edge)) fail("mean_edge must be finite and > 0");
  if (!(o.near_rel >= 0.0) || !(o.far_rel > o.near_rel) || !std::isfinite(o.far_rel))
    fail("near_rel and far_rel must satisfy 0 <= near < far");
  if (!(o.strip_rel > 0.0) || !std::isfinite(o.strip_rel)) fail("strip_rel must be > 0");
  if (!(o.cone_deg > 0.0 && o.cone_deg < 90.0)) fail("cone_deg must be in (0, 90)");
  if (!(o.flat_deg > 0.0 && o.flat_deg < 90.0)) fail("flat_deg must be in (0, 90)");
  if (!(o.max_move_rel > 0.0) || !std::isfinite(o.max_move_rel)) fail("max_move_rel must be > 0");
  if (!(o.min_area_rel >= 0.0) || !std::isfinite(o.min_area_rel)) fail("min_area_rel must be >= 0");
  if (!(o.corner_rel >= 0.0) || !std::isfinite(o.corner_rel)) fail("corner_rel must be >= 0");
  if (!(o.max_turn_deg > 0.0 && o.max_turn_deg <= 180.0)) fail("max_turn_deg must be in (0, 180]");
  if (!(o.fill_max_turn_deg > 0.0 && o.fill_max_turn_deg <= 180.0)) fail("fill_max_turn_deg must be in (0, 180]");
  if (o.passes < 0 || o.bisection_steps < 0) fail("passes and bisection_steps must be >= 0");
  if (!(o.min_area >= 0.0) || !std::isfinite(o.min_area)) fail("min_area must be >= 0");
  if (!(o.corner_near_rel >= 0.0) || !(o.corner_walk_rel >= o.corner_near_rel) || !std::isfinite(o.corner_walk_rel))
    fail("corner_near_rel and corner_walk_rel must satisfy 0 <= near <= walk");
  if (!(o.corner_merge_deg > 0.0 && o.corner_merge_deg < 90.0)) fail("corner_merge_deg must be in (0, 90)");
  if (!(o.corner_share >= 0.0 && o.corner_share <= 1.0)) fail("corner_share must be in [0, 1]");
  if (!(o.corner_residual_rel >= 0.0) || !std::isfinite(o.corner_residual_rel))
    fail("corner_residual_rel must be >= 0");
}

struct Plane {
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;  // normal.x = offset
};

struct Side {
  Vec3 n = Vec3::Zero();  // current normal of the side's face at the edge
  Vec3 u = Vec3::Zero();  // in the side, away from the edge
  Plane plane;
};

struct Rim {
  PointId point = kInvalid;
  Vec3 t = Vec3::Zero();
  Side side[2];
  bool fitted[2] = {false, false};  // the side's plane is its far keel's (not its face at the edge)
};

// The point of the line where planes a and b meet nearest v; false when they are nearly
// parallel.
bool nearest_on_planes_line(const Plane& a, const Plane& b, const Vec3& v, Vec3& x) {
  const double c = a.normal.dot(b.normal);
  const double ra = a.offset - a.normal.dot(v), rb = b.offset - b.normal.dot(v);
  const double det = 1.0 - c * c;
  if (!(det > 1e-6)) return false;
  const double alpha = (ra - c * rb) / det, beta = (rb - c * ra) / det;
  x = v + alpha * a.normal + beta * b.normal;
  return true;
}

// The point nearest, in least squares, planes that span a corner (their normals' tensor's
// smallest over largest eigenvalue at least min_share), solved about v; false otherwise.
bool nearest_to_planes(std::span<const Plane> planes, const Vec3& v, double min_share, Vec3& x) {
  Eigen::Matrix3d tensor = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  for (const Plane& p : planes) {
    tensor += p.normal * p.normal.transpose();
    rhs += (p.offset - p.normal.dot(v)) * p.normal;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(tensor);
  const Vec3 lambda = eig.eigenvalues();  // ascending
  if (!(lambda(2) > 0.0) || !(lambda(0) >= min_share * lambda(2))) return false;
  x = v + eig.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eig.eigenvectors().transpose() * rhs;
  return true;
}

struct Move {
  PointId point = kInvalid;
  Vec3 target = Vec3::Zero();
};

// A corner for RimFarPlaneOptions::corners_only: an inner or common sharp point of three or
// more recovered edges, not a spur. On a junction curve too: its planes come from the chains
// that are one patch's edges (a junction curve's points have no far planes of their own).
bool is_chain_corner(const PatchComplex& complex, const std::vector<std::vector<PointId>>& along_of,
                     const std::vector<char>& spur, PointId p) {
  const std::size_t i = static_cast<std::size_t>(p);
  const PointKind kind = complex.kind(p);
  return (kind == PointKind::Inner || kind == PointKind::Common) && !spur[i] && along_of[i].size() >= 3;
}

// RimFarPlaneOptions::corners_only: targets for the corners (inner or common sharp points
// with three or more recovered edges) from the far planes of the planned rim points
// corner_near_rel .. corner_walk_rel ||e|| along their chains, merged per face, and for the
// chain points nearer the corner (the line of their chain's two merged faces). Reads the
// positions only.
std::vector<Move> plan_corners(const PatchComplex& complex, const RimFarPlaneOptions& o,
                               const std::vector<std::vector<PointId>>& along_of, const std::vector<char>& spur,
                               const std::vector<Rim>& rims, const std::vector<char>& planned,
                               RimFarPlaneReport& rep) {
  const double e = o.mean_edge;
  const std::size_t n_points = along_of.size();
  std::vector<std::int32_t> rim_of(n_points, -1);
  for (std::size_t i = 0; i < rims.size(); ++i) {
    const std::size_t p = static_cast<std::size_t>(rims[i].point);
    if (planned[p]) rim_of[p] = static_cast<std::int32_t>(i);
  }
  const double merge = std::cos(o.corner_merge_deg * std::numbers::pi / 180.0);
  constexpr int kMaxSteps = 64;  // the walk's bound besides corner_walk_rel (zero-length edges)
  std::vector<char> claimed(n_points, 0);
  std::vector<Move> added;
  struct Chain {
    std::vector<PointId> path;       // the points nearer the corner than corner_near_rel
    std::vector<std::int32_t> rims;  // planned rim points corner_near_rel .. corner_walk_rel out
    std::vector<int> faces;          // the merged faces its rims' planes went to
  };
  struct Face {
    Vec3 normal_sum = Vec3::Zero();
    Vec3 point_sum = Vec3::Zero();
    int count = 0;
  };
  std::vector<Chain> chains;
  std::vector<Face> faces;
  std::vector<Plane> merged;
  for (PointId c = 0; c < complex.points_size(); ++c) {
    const std::size_t ci = static_cast<std::size_t>(c);
    if (!is_chain_corner(complex, along_of, spur, c)) continue;
    ++rep.corners;
    const Vec3 v = complex.position(c);
    chains.clear();
    faces.clear();
    for (const PointId first : along_of[ci]) {
      Chain chain;
      PointId prev = c, cur = first;
      double arc = 0.0;
      for (int step = 0; step < kMaxSteps; ++step) {
        const std::size_t k = static_cast<std::size_t>(cur);
        arc += (complex.position(cur) - complex.position(prev)).norm();
        if (arc > o.corner_walk_rel * e || spur[k]) break;
        if (arc < o.corner_near_rel * e)
          chain.path.push_back(cur);
        else if (rim_of[k] >= 0)
          chain.rims.push_back(rim_of[k]);
        const std::vector<PointId>& along = along_of[k];
        if (along.size() != 2) {  // another chain end: not this corner's to move
          if (!chain.path.empty() && chain.path.back() == cur) chain.path.pop_back();
          break;
        }
        const PointId next = along[0] == prev ? along[1] : along[0];
        prev = cur;
        cur = next;
      }
      // One plane per face: the chains on either side of a face each fitted it.
      for (const std::int32_t r : chain.rims)
        for (int side = 0; side < 2; ++side) {
          const Rim& rim = rims[static_cast<std::size_t>(r)];
          if (!rim.fitted[side]) continue;
          const Plane& p = rim.side[side].plane;
          int face = -1;
          for (std::size_t f = 0; f < faces.size() && face < 0; ++f)
            if (faces[f].normal_sum.normalized().dot(p.normal) >= merge) face = static_cast<int>(f);
          if (face < 0) {
            face = static_cast<int>(faces.size());
            faces.emplace_back();
          }
          Face& f = faces[static_cast<std::size_t>(face)];
          f.normal_sum += p.normal;
          f.point_sum += v + (p.offset - p.normal.dot(v)) * p.normal;  // p's point nearest v
          ++f.count;
          if (std::find(chain.faces.begin(), chain.faces.end(), face) == chain.faces.end()) chain.faces.push_back(face);
        }
      chains.push_back(std::move(chain));
    }
    if (faces.size() < 3) continue;
    merged.clear();
    for (const Face& f : faces) {
      Plane p;
      p.normal = f.normal_sum.normalized();
      p.offset = p.normal.dot(f.point_sum / static_cast<double>(f.count));
      merged.push_back(p);
    }
    Vec3 x;
    if (!nearest_to_planes(merged, v, o.corner_share, x) || !((x - v).norm() <= o.max_move_rel * e)) continue;
    bool on_every_plane = true;
    for (const Plane& p : merged) on_every_plane = on_every_plane && std::abs(p.normal.dot(x) - p.offset) <= o.corner_residual_rel * e;
    if (!on_every_plane) continue;
    added.push_back(Move{c, x});
    ++rep.corners_planned;
    for (const Chain& chain : chains) {
      if (chain.faces.size() != 2) continue;  // the chain's own two faces, or nothing to follow
      const Plane& a = merged[static_cast<std::size_t>(chain.faces[0])];
      const Plane& b = merged[static_cast<std::size_t>(chain.faces[1])];
      for (const PointId q : chain.path) {
        const Vec3 w = complex.position(q);
        Vec3 y;
        if (claimed[static_cast<std::size_t>(q)] || !nearest_on_planes_line(a, b, w, y) ||
            !((y - w).norm() <= o.max_move_rel * e))
          continue;
        claimed[static_cast<std::size_t>(q)] = 1;
        added.push_back(Move{q, y});
        ++rep.corner_chain_points;
      }
    }
  }
  return added;
}

Vec3 face_normal(const PatchComplex& complex, const PatchMesh& m, FaceId f) {
  const Tri t = m.face_points(f);
  return triangle_normal(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
}

Vec3 face_centroid(const PatchComplex& complex, const PatchMesh& m, FaceId f) {
  const Tri t = m.face_points(f);
  return triangle_centroid(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
}

}  // namespace

RimFarPlaneReport move_rims_to_far_planes(PatchComplex& complex, const MeshRecoveringState& state,
                                          const RimFarPlaneOptions& o) {
  check_options(o);
  RimFarPlaneReport rep;
  const double e = o.mean_edge;
  const std::size_t n_points = static_cast<std::size_t>(complex.points_size());
  // The keel: faces with no sharp corner, at their current positions.
  std::vector<HermiteUnit> keel_units;
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const Tri t = m.face_points(f);
      if (state.is_sharp_point(t[0]) || state.is_sharp_point(t[1]) || state.is_sharp_point(t[2])) continue;
      HermiteUnit u = make_hermite_unit(complex, FaceRef{i, f});
      if (u.area > 0.0) keel_units.push_back(u);
    }
  }
  const double reach = std::hypot(o.far_rel, o.strip_rel) * e;
  const HermiteCollection keel(std::move(keel_units), reach);
  const std::span<const HermiteUnit> units = keel.units();
  const double cone = std::cos(o.cone_deg * std::numbers::pi / 180.0);
  const double flat = std::cos(o.flat_deg * std::numbers::pi / 180.0);

  std::vector<char> edge_point(n_points, 0);
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (complex.kind(p) == PointKind::Inner)
      edge_point[static_cast<std::size_t>(p)] = on_recovered_sharp_edge(complex, state, p, o.cos_theta);

  // Side s's far plane for a rim point at v, or why not: too little keel in the strip
  // (Small), one half of it empty (Narrow: the side ends within far_rel), or the halves
  // not flat (Bent).
  enum class Fit { Ok, Small, Narrow, Bent };
  std::vector<std::int32_t> near, used;  // reused by every fit (one per rim point and side)
  auto fit_side = [&](const Vec3& v, const Vec3& t, Side& s, PatchId patch) -> Fit {
    near.clear();
    const PatchId only[1] = {patch};
    keel.gather_indices(v, reach, std::span<const PatchId>(only, 1), near);
    Vec3 sum_n = Vec3::Zero(), half_n[2] = {Vec3::Zero(), Vec3::Zero()};
    double sum_a = 0.0;
    const double mid = 0.5 * (o.near_rel + o.far_rel) * e;
    used.clear();
    for (const std::int32_t i : near) {
      const HermiteUnit& u = units[static_cast<std::size_t>(i)];
      const Vec3 d = u.center - v;
      const double along = d.dot(t), away = d.dot(s.u), height = d.dot(s.n);
      if (std::abs(along) > o.strip_rel * e || away < o.near_rel * e || away > o.far_rel * e) continue;
      if (std::abs(height) > o.far_rel * e || u.normal.dot(s.n) < cone) continue;
      sum_n += u.area * u.normal;
      sum_a += u.area;
      half_n[away < mid ? 0 : 1] += u.area * u.normal;
      used.push_back(i);
    }
    if (!(sum_a >= o.min_area_rel * e * e) || !(sum_a > 0.0)) return Fit::Small;
    if (!(half_n[0].norm() > 0.0 && half_n[1].norm() > 0.0)) return Fit::Narrow;
    if (half_n[0].normalized().dot(half_n[1].normalized()) < flat) return Fit::Bent;
    const Vec3 n = sum_n.normalized();
    double off = 0.0;
    for (const std::int32_t i : used) {
      const HermiteUnit& u = units[static_cast<std::size_t>(i)];
      off += u.area * n.dot(u.center);
    }
    s.plane.normal = n;
    s.plane.offset = off / sum_a;
    return Fit::Ok;
  };

  // Points of recovered edges with their neighbours along recovered edges; the ends of
  // chains (corners, junction meetings, spurs longer than one edge: not two such
  // neighbours) keep everything within corner_rel ||e|| where it is.
  std::vector<std::vector<PointId>> along_of(n_points);
  std::vector<char> in_chain(n_points, 0);
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (complex.kind(p) == PointKind::Unused || !state.is_sharp_point(p)) continue;
    if (!edge_point[static_cast<std::size_t>(p)] && !on_recovered_sharp_edge(complex, state, p, o.cos_theta)) continue;
    in_chain[static_cast<std::size_t>(p)] = 1;
    std::vector<PointId>& along = along_of[static_cast<std::size_t>(p)];
    for (const PointId q : complex.point_neighbours(p))
      if (state.is_sharp_point(q) && is_recovered_sharp_edge(complex, p, q, o.cos_theta)) along.push_back(q);
  }
  // A single-edge spur (prune_spurs): an inner chain point (one patch: a junction curve
  // never ends in one) whose one recovered edge leads to a point with three or more. Such
  // an edge is sharp through a sliver beside the rim, not a feature; left in, its ends
  // would be chain ends and hold the rim within corner_rel.
  std::vector<char> spur(n_points, 0);
  if (o.prune_spurs) {
    for (PointId p = 0; p < complex.points_size(); ++p) {
      const std::vector<PointId>& along = along_of[static_cast<std::size_t>(p)];
      if (in_chain[static_cast<std::size_t>(p)] && complex.kind(p) == PointKind::Inner && along.size() == 1 &&
          along_of[static_cast<std::size_t>(along[0])].size() >= 3)
        spur[static_cast<std::size_t>(p)] = 1;
    }
    for (PointId p = 0; p < complex.points_size(); ++p) {
      if (!spur[static_cast<std::size_t>(p)]) continue;
      std::vector<PointId>& at = along_of[static_cast<std::size_t>(along_of[static_cast<std::size_t>(p)][0])];
      at.erase(std::remove(at.begin(), at.end(), p), at.end());
      ++rep.spurs_pruned;
    }
  }
  std::vector<Vec3> ends;
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!in_chain[static_cast<std::size_t>(p)] || spur[static_cast<std::size_t>(p)]) continue;
    if (along_of[static_cast<std::size_t>(p)].size() != 2 || !edge_point[static_cast<std::size_t>(p)])
      ends.push_back(complex.position(p));
  }
  const double corner_r = o.corner_rel * e;
  const PointGrid end_grid(ends, corner_r > 0.0 ? corner_r : e);
  std::vector<std::int32_t> found_end;
  // corners_only uses the rims within corner_walk_rel along a chain from a corner, so
  // within that distance of it: the others are not fitted (a third of the step's cost).
  std::vector<Vec3> corners;
  if (o.corners_only)
    for (PointId p = 0; p < complex.points_size(); ++p)
      if (in_chain[static_cast<std::size_t>(p)] && is_chain_corner(complex, along_of, spur, p))
        corners.push_back(complex.position(p));
  const double walk_r = o.corner_walk_rel * e;
  const PointGrid corner_grid(corners, walk_r > 0.0 ? walk_r : e);
  std::vector<Rim> rims;
  std::vector<PointId> unfitted;  // chain points whose own far planes were not accepted
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (!edge_point[static_cast<std::size_t>(p)] || spur[static_cast<std::size_t>(p)]) continue;
    const std::vector<PointId>& along = along_of[static_cast<std::size_t>(p)];
    if (along.size() != 2) continue;
    if (corner_r > 0.0) {
      found_end.clear();
      end_grid.points_within(complex.position(p), corner_r, found_end);
      if (!found_end.empty()) continue;
    }
    if (o.corners_only) {
      found_end.clear();
      corner_grid.points_within(complex.position(p), walk_r, found_end);
      if (found_end.empty()) continue;
    }
    ++rep.edge_points;
    const Vec3 v = complex.position(p);
    const Vec3 d0 = complex.position(along[0]) - v, d1 = complex.position(along[1]) - v;
    if (!(d0.norm() > 0.0 && d1.norm() > 0.0)) continue;
    const Vec3 tt = d0.normalized() - d1.normalized();
    if (!(tt.norm() > 1e-6)) continue;
    Rim rim;
    rim.point = p;
    rim.t = tt.normalized();
    const std::vector<HalfedgeRef> copies = complex.edge_copies(p, along[0]);
    if (copies.size() != 1) continue;
    const PatchMesh& m = complex.patch(copies[0].patch);
    const FaceId fa = m.face(copies[0].halfedge), fb = m.face(PatchMesh::opposite(copies[0].halfedge));
    if (fa == kInvalid || fb == kInvalid) continue;
    bool ok = true;
    const FaceId faces[2] = {fa, fb};
    Fit fit[2] = {Fit::Small, Fit::Small};
    for (int k = 0; k < 2 && ok; ++k) {
      Side& s = rim.side[k];
      s.n = face_normal(complex, m, faces[k]);
      Vec3 u = rim.t.cross(s.n);
      if (!(u.norm() > 1e-9)) { ok = false; break; }
      u.normalize();
      if ((face_centroid(complex, m, faces[k]) - v).dot(u) < 0.0) u = -u;
      s.u = u;
      fit[k] = fit_side(v, rim.t, s, copies[0].patch);
      // Only a narrow side is replaced: not one with too little keel (a feature lower
      // than the strip), nor a bent one (a fillet, a curved side).
      ok = fit[k] == Fit::Ok || (o.one_side && fit[k] == Fit::Narrow);
    }
    if (!ok || (fit[0] != Fit::Ok && fit[1] != Fit::Ok)) {
      unfitted.push_back(p);
      continue;
    }
    // One side only (session 13): the other side's plane is its face at the edge through
    // the point, so the point slides along that face onto the accepted far plane.
    bool one_sided = false;
    for (int k = 0; k < 2; ++k)
      if (fit[k] != Fit::Ok) {
        rim.side[k].plane.normal = rim.side[k].n;
        rim.side[k].plane.offset = rim.side[k].n.dot(v);
        one_sided = true;
      }
    if (!(rim.side[0].plane.normal.dot(rim.side[1].plane.normal) < o.cos_theta)) continue;
    rep.one_sided += one_sided;
    for (int k = 0; k < 2; ++k) rim.fitted[k] = fit[k] == Fit::Ok;
    rims.push_back(rim);
  }
  rep.fitted = rims.size();

  // Targets: the point of the two planes' line nearest the point.
  std::vector<Move> moves;
  double sum_move = 0.0;
  std::vector<char> planned(n_points, 0);
  for (const Rim& r : rims) {
    const Vec3 v = complex.position(r.point);
    Vec3 x;
    if (!nearest_on_planes_line(r.side[0].plane, r.side[1].plane, v, x)) continue;
    if (!((x - v).norm() <= o.max_move_rel * e)) continue;
    moves.push_back(Move{r.point, x});
    planned[static_cast<std::size_t>(r.point)] = 1;
    sum_move += (x - v).norm() / e;
  }
  rep.planned = moves.size();
  rep.mean_move = moves.empty() ? 0.0 : sum_move / static_cast<double>(moves.size());
  // Only the corners and the chain points beside them move: the rims had their moves. Their
  // targets lie on their chains' lines already, so they are not smoothed, and no gap is filled.
  if (o.corners_only) moves = plan_corners(complex, o, along_of, spur, rims, planned, rep);
  // A single chain point whose own fit failed between two neighbours with targets follows
  // them (fill_gaps): its fit reads the strip through its own edge's two faces, and where
  // one of them is a twisted strip triangle the cone and the halves' flatness reject a
  // side whose keel its neighbours fit. Left in place, it is the kink the smoothing below
  // exists to avoid (s2 rand_poly_5 rounded64: a strip triangle turned over at it).
  std::vector<char> gap_point(n_points, 0);  // the points whose move is their neighbours'
  if (o.fill_gaps && !o.corners_only && !unfitted.empty()) {
    std::vector<Vec3> planned_move(n_points, Vec3::Zero());
    for (const Move& mv : moves) planned_move[static_cast<std::size_t>(mv.point)] = mv.target - complex.position(mv.point);
    std::vector<Move> filled;
    for (const PointId p : unfitted) {
      const std::vector<PointId>& along = along_of[static_cast<std::size_t>(p)];
      const std::size_t a = static_cast<std::size_t>(along[0]), b = static_cast<std::size_t>(along[1]);
      if (!planned[a] || !planned[b]) continue;
      filled.push_back(Move{p, Vec3(complex.position(p) + (0.5 * planned_move[a] + 0.5 * planned_move[b]))});
    }
    for (const Move& mv : filled) {
      moves.push_back(mv);
      planned[static_cast<std::size_t>(mv.point)] = 1;
      gap_point[static_cast<std::size_t>(mv.point)] = 1;
    }
    rep.gap_filled = filled.size();
  }
  // Along a chain the moves are smoothed 1-2-1 (a neighbour without a target counts as
  // not moving), and a point none of whose chain neighbours has a target stays: an
  // isolated move makes a kink, whose triangles along the edge become caps or fins, and
  // two neighbours fitted to slightly different planes make a zig-zag.
  if (o.chain_smooth && !o.corners_only) {
    std::vector<Vec3> disp(n_points, Vec3::Zero());
    for (const Move& mv : moves) disp[static_cast<std::size_t>(mv.point)] = mv.target - complex.position(mv.point);
    std::vector<Move> kept;
    for (const Move& mv : moves) {
      const std::vector<PointId>& along = along_of[static_cast<std::size_t>(mv.point)];
      int moving = 0;
      for (const PointId q : along) moving += planned[static_cast<std::size_t>(q)];
      if (moving == 0) continue;
      Vec3 d = 2.0 * disp[static_cast<std::size_t>(mv.point)];
      for (const PointId q : along) d += disp[static_cast<std::size_t>(q)];
      kept.push_back(Move{mv.point, Vec3(complex.position(mv.point) + 0.25 * d)});
    }
    moves.swap(kept);
  }
  // The flip guard of VertexSharpen, and no triangle around the point turning by more
  // than max_turn_deg from its normal before the move (a short move that turns a
  // triangle that much is folding a small one, not straightening it); fill_max_turn_deg
  // for a gap's point, whose move no fit of its own supports.
  const double turn_cos = std::cos(o.max_turn_deg * std::numbers::pi / 180.0);
  const double gap_turn_cos = std::cos(std::min(o.max_turn_deg, o.fill_max_turn_deg) * std::numbers::pi / 180.0);
  auto safe = [&](PointId p, const Vec3& x) {
    if (!move_keeps_orientation(complex, state, p, x, o.min_area)) return false;
    if (!(o.max_turn_deg < 180.0)) return true;
    const double least_cos = gap_point[static_cast<std::size_t>(p)] ? gap_turn_cos : turn_cos;
    bool ok = true;
    for_each_face_around(complex, p, [&](FaceRef, const Tri& t) {
      if (!ok) return;
      Vec3 a = complex.position(t[0]), b = complex.position(t[1]), c = complex.position(t[2]);
      const Vec3 before = triangle_cross(a, b, c);
      (t[0] == p ? a : t[1] == p ? b : c) = x;
      const Vec3 after = triangle_cross(a, b, c);
      if (!(before.norm() > 0.0 && after.norm() > 0.0)) return;
      ok = before.normalized().dot(after.normalized()) >= least_cos;
    });
    return ok;
  };
  auto safe_position = [&](PointId p, const Vec3& target) {
    if (safe(p, target)) return target;
    const Vec3 v = complex.position(p);
    double lo = 0.0, hi = 1.0;
    for (int k = 0; k < o.bisection_steps; ++k) {
      const double mid = 0.5 * (lo + hi);
      if (safe(p, v + mid * (target - v)))
        lo = mid;
      else
        hi = mid;
    }
    return Vec3(v + lo * (target - v));
  };
  for (int pass = 0; pass < o.passes; ++pass)
    for (const Move& mv : moves) {
      const Vec3 v = complex.position(mv.point);
      if (v == mv.target) continue;
      const Vec3 x = safe_position(mv.point, mv.target);
      if (x == mv.target)
        ++rep.moves;
      else if (x == v)
        ++rep.blocked;
      else
        ++rep.clamped;
      complex.set_position(mv.point, x);
    }
  return rep;
}

}  // namespace whet
