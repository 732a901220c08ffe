// Self-intersection repair. See recover/untangle.h.
#include "recover/untangle.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "kernel/bvh.h"
#include "kernel/errors.h"
#include "kernel/faces_around.h"
#include "kernel/mesh_soup.h"
#include "kernel/parallel.h"
#include "kernel/predicates.h"
#include "kernel/triangle_intersection.h"

namespace whet {
namespace {

// The complex as a soup whose point indices are the PointIds (no compaction), so that
// the intersecting pairs name points of the complex directly.
MeshSoup soup_by_point_id(const PatchComplex& complex) {
  MeshSoup soup;
  soup.positions = complex.positions();
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    for (FaceId f = 0; f < m.faces_size(); ++f)
      if (!m.is_deleted_face(f)) soup.triangles.push_back(m.face_points(f));
  }
  return soup;
}

using Pair = std::pair<FaceId, FaceId>;

// The intersecting pairs with at least one "moved" triangle (one with a point away from
// its reference: only those can be untangled), found incrementally. The tree is built
// over the boxes at the start; the triangles around points moved since (dirty) are left
// out of it and tested directly against every query, with their current boxes, until
// there are more than kMaxDirty of them and the tree is built anew.
class PairFinder {
 public:
  // With `face_patch` (one patch per soup face), only pairs of two patches are looked for:
  // most overlapping boxes are neighbours in one patch, and their exact tests are most of
  // the cost.
  // With `shared_point`, pairs sharing exactly one point are tested too (sp15).
  // With `reach` (one position per soup point), the points only ever move within the box
  // of their soup position and their reach position (undo_crossing_moves: from after the
  // step back towards before it): the tree is built once over those swept boxes, a
  // superset of every box a face takes, and each query filters by the faces' current
  // boxes, so no face goes stale and the tree is never rebuilt (the same pairs).
  PairFinder(const MeshSoup& soup, std::vector<char> moved_point, int threads,
             const std::vector<PatchId>* face_patch = nullptr, bool shared_point = false,
             std::span<const Vec3> reach = {})
      : soup_(soup), moved_point_(std::move(moved_point)), threads_(threads), face_patch_(face_patch),
        shared_point_(shared_point), reach_(reach) {
    if (!reach_.empty() && reach_.size() != soup_.positions.size())
      throw InvalidInput("PairFinder: one reach position per point expected");
    const std::size_t n = soup_.triangles.size();
    degenerate_.assign(n, 0);
    for (std::size_t f = 0; f < n; ++f) degenerate_[f] = is_degenerate(static_cast<FaceId>(f));
    rebuild_tree();
    faces_of_point_.assign(soup_.positions.size(), {});
    for (std::size_t f = 0; f < n; ++f)
      for (const PointId p : soup_.triangles[f])
        faces_of_point_[static_cast<std::size_t>(p)].push_back(static_cast<FaceId>(f));
  }

  // Every pair with a moved triangle, sorted (i < j).
  std::vector<Pair> all_pairs() {
    std::vector<FaceId> faces;
    for (std::size_t f = 0; f < soup_.triangles.size(); ++f)
      if (is_moved(static_cast<FaceId>(f))) faces.push_back(static_cast<FaceId>(f));
    return pairs_of(faces);
  }

  // After the points in `points` moved (soup positions updated): the pairs updated.
  std::vector<Pair> update(const std::vector<PointId>& points, const std::vector<Pair>& pairs) {
    std::vector<FaceId> touched;
    for (const PointId p : points)
      for (const FaceId f : faces_of_point_[static_cast<std::size_t>(p)]) touched.push_back(f);
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    for (const FaceId f : touched) {
      degenerate_[static_cast<std::size_t>(f)] = is_degenerate(f);
      if (swept()) continue;  // its swept box in the tree still holds it
      if (!dirty_[static_cast<std::size_t>(f)]) dirty_list_.push_back(f);
      dirty_[static_cast<std::size_t>(f)] = 1;
    }
    // Every query also scans the dirty list; past a few hundred stale boxes (a step that
    // moved every sharp point) that scan is quadratic, and a fresh tree is cheaper.
    if (dirty_list_.size() > kMaxDirty) rebuild_tree();
    auto is_touched = [&](FaceId f) { return std::binary_search(touched.begin(), touched.end(), f); };
    std::vector<Pair> out;
    for (const Pair& q : pairs)
      if (!is_touched(q.first) && !is_touched(q.second)) out.push_back(q);
    const std::vector<Pair> fresh = pairs_of(touched);
    out.insert(out.end(), fresh.begin(), fresh.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

 private:
  static constexpr std::size_t kMaxDirty = 256;

  bool swept() const { return !reach_.empty(); }

  // The tree over every face's current box (degenerate faces: none); no box is stale.
  // Swept: every face's box over its current and reach positions (a degenerate face may
  // stop being one).
  void rebuild_tree() {
    const std::size_t n = soup_.triangles.size();
    std::vector<Aabb> boxes(n);
    for (std::size_t f = 0; f < n; ++f) {
      if (swept()) {
        boxes[f] = box(static_cast<FaceId>(f));
        for (const PointId p : soup_.triangles[f]) boxes[f].extend(reach_[static_cast<std::size_t>(p)]);
      } else if (!degenerate_[f]) {
        boxes[f] = box(static_cast<FaceId>(f));
      }
    }
    tree_ = AabbTree(std::move(boxes));
    dirty_.assign(n, 0);
    dirty_list_.clear();
  }

  const Vec3& pos(PointId p) const { return soup_.positions[static_cast<std::size_t>(p)]; }
  bool is_degenerate(FaceId f) const {
    const Tri& t = soup_.triangles[static_cast<std::size_t>(f)];
    return is_degenerate_triangle(pos(t[0]), pos(t[1]), pos(t[2]));
  }
  Aabb box(FaceId f) const {
    Aabb b;
    for (const PointId p : soup_.triangles[static_cast<std::size_t>(f)]) b.extend(pos(p));
    return b;
  }
  bool is_moved(FaceId f) const {
    for (const PointId p : soup_.triangles[static_cast<std::size_t>(f)])
      if (moved_point_[static_cast<std::size_t>(p)]) return true;
    return false;
  }
  // Triangles that share a point are not counted (count_self_intersections' rule),
  // unless shared_point_ is set and they share exactly one: then they are tested with the
  // same exact predicate, which treats the shared point alone as touching (a crossing
  // beyond the shared point, kernel/shared_point_crossings.h). Pairs sharing an edge never.
  bool intersect(FaceId a, FaceId b) const {
    const Tri& ta = soup_.triangles[static_cast<std::size_t>(a)];
    const Tri& tb = soup_.triangles[static_cast<std::size_t>(b)];
    int shared = 0;
    for (const PointId x : ta)
      for (const PointId y : tb)
        if (x == y) ++shared;
    if (shared > (shared_point_ ? 1 : 0)) return false;
    if (shared == 1 && meet_at_shared_point_only(ta, tb)) return false;
    return triangles_intersect({pos(ta[0]), pos(ta[1]), pos(ta[2])}, {pos(tb[0]), pos(tb[1]), pos(tb[2])});
  }

  // Two triangles sharing exactly one point index: true when the other two points of one
  // lie strictly on one side of the other's plane, so that they meet at the shared point
  // only (touching, not crossing). Decides most neighbours around a point with two
  // orientation tests, where triangles_intersect would take a dozen.
  bool meet_at_shared_point_only(const Tri& ta, const Tri& tb) const {
    const auto one_side = [&](const Tri& plane, const Tri& other) {
      int side = 0;
      for (const PointId p : other) {
        if (p == plane[0] || p == plane[1] || p == plane[2]) continue;
        const int o = orient3d(pos(plane[0]), pos(plane[1]), pos(plane[2]), pos(p));
        if (o == 0 || (side != 0 && o != side)) return false;
        side = o;
      }
      return true;
    };
    return one_side(ta, tb) || one_side(tb, ta);
  }

  // The pairs (i < j) that the faces in `faces` (sorted) make with any other face.
  std::vector<Pair> pairs_of(const std::vector<FaceId>& faces) const {
    std::vector<std::vector<Pair>> hits(faces.size());
    parallel_for(faces.size(), threads_, [&](std::size_t begin, std::size_t end) {
      for (std::size_t k = begin; k < end; ++k) {
        const FaceId a = faces[k];
        if (degenerate_[static_cast<std::size_t>(a)]) continue;
        const Aabb qa = box(a);
        auto consider = [&](FaceId b) {
          if (b == a || degenerate_[static_cast<std::size_t>(b)]) return;
          if (face_patch_ && (*face_patch_)[static_cast<std::size_t>(a)] ==
                                 (*face_patch_)[static_cast<std::size_t>(b)])
            return;
          if (intersect(a, b)) hits[k].push_back({std::min(a, b), std::max(a, b)});
        };
        tree_.for_each_overlap(qa, [&](std::int32_t b) {
          if (swept()) {
            if (box(b).overlaps(qa)) consider(b);  // the tree's box holds the current one
          } else if (!dirty_[static_cast<std::size_t>(b)]) {
            consider(b);  // a dirty box is stale
          }
        });
        for (const FaceId b : dirty_list_)
          if (box(b).overlaps(qa)) consider(b);
      }
    });
    std::vector<Pair> out;
    for (const auto& h : hits) out.insert(out.end(), h.begin(), h.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }

  const MeshSoup& soup_;
  std::vector<char> moved_point_;
  int threads_;
  const std::vector<PatchId>* face_patch_;
  bool shared_point_ = false;
  std::span<const Vec3> reach_;
  AabbTree tree_;
  std::vector<char> degenerate_, dirty_;
  std::vector<FaceId> dirty_list_;
  std::vector<std::vector<FaceId>> faces_of_point_;
};

// The repair's guard: moving p to x may not make a face around p fail the operators'
// guard (state.keeps_orientation, area above min_area) when it passes now. A face that
// fails already (the fold being repaired often does) does not block the move: with
// move_keeps_orientation() it would block every move of its three points.
bool no_face_gets_worse(const PatchComplex& complex, const MeshRecoveringState& state, PointId p,
                        const Vec3& x, double min_area) {
  bool ok = true;
  for_each_face_around(complex, p, [&](FaceRef f, const Tri& t) {
    if (!ok) return;
    const Vec3 now = triangle_cross(complex.position(t[0]), complex.position(t[1]), complex.position(t[2]));
    if (!(0.5 * now.norm() > min_area) || !state.keeps_orientation(f, now, now)) return;
    const Vec3& a = t[0] == p ? x : complex.position(t[0]);
    const Vec3& b = t[1] == p ? x : complex.position(t[1]);
    const Vec3& c = t[2] == p ? x : complex.position(t[2]);
    const Vec3 moved = triangle_cross(a, b, c);
    ok = 0.5 * moved.norm() > min_area && state.keeps_orientation(f, moved, now);
  });
  return ok;
}

// As flip_safe_position() with no_face_gets_worse() as the test.
Vec3 repair_safe_position(const PatchComplex& complex, const MeshRecoveringState& state, PointId p,
                          const Vec3& target, double min_area, int steps) {
  if (no_face_gets_worse(complex, state, p, target, min_area)) return target;
  const Vec3 v = complex.position(p);
  double lo = 0.0, hi = 1.0;
  for (int s = 0; s < steps; ++s) {
    const double mid = 0.5 * (lo + hi);
    (no_face_gets_worse(complex, state, p, v + mid * (target - v), min_area) ? lo : hi) = mid;
  }
  return v + lo * (target - v);
}

// After a step moved `moved` (complex positions; `soup` not yet): the crossing pairs are
// updated, and while a pair not in `allowed` (sorted) has a point in `moved` that is
// `movable`, that point goes half way back to `start`, up to `halvings` times (counted
// per point in `halved`), then all the way, after which it is no longer movable and
// leaves `moved`. Returns how many points went all the way back.
std::size_t undo_new_crossings(PatchComplex& complex, MeshSoup& soup, PairFinder& finder,
                               const std::vector<Pair>& allowed, std::vector<Pair>& pairs,
                               std::vector<PointId>& moved, std::span<const Vec3> start,
                               std::vector<char>& movable, int halvings, std::vector<int>& halved,
                               const std::vector<PatchId>* face_patch = nullptr) {
  std::sort(moved.begin(), moved.end());
  std::vector<PointId> changed = moved;
  std::size_t reverted = 0;
  while (!changed.empty()) {
    for (const PointId p : changed) soup.positions[static_cast<std::size_t>(p)] = complex.position(p);
    pairs = finder.update(changed, pairs);
    changed.clear();
    for (const Pair& q : pairs) {
      if (std::binary_search(allowed.begin(), allowed.end(), q)) continue;
      if (face_patch && (*face_patch)[static_cast<std::size_t>(q.first)] ==
                            (*face_patch)[static_cast<std::size_t>(q.second)])
        continue;  // only pairs of two patches count
      for (const FaceId f : {q.first, q.second})
        for (const PointId p : soup.triangles[static_cast<std::size_t>(f)])
          if (std::binary_search(moved.begin(), moved.end(), p) && movable[static_cast<std::size_t>(p)])
            changed.push_back(p);
    }
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    std::vector<PointId> back;
    for (const PointId p : changed) {
      const auto k = static_cast<std::size_t>(p);
      if (halved[k]++ < halvings) {
        complex.set_position(p, Vec3(0.5 * (complex.position(p) + start[k])));
      } else {
        complex.set_position(p, start[k]);
        movable[k] = 0;
        back.push_back(p);
      }
    }
    reverted += back.size();
    std::vector<PointId> kept;
    std::set_difference(moved.begin(), moved.end(), back.begin(), back.end(), std::back_inserter(kept));
    if (!back.empty()) moved = std::move(kept);
  }
  return reverted;
}

}  // namespace

std::size_t undo_crossing_moves(PatchComplex& complex, std::span<const Vec3> before, int halvings, int threads,
                                bool between_patches_only) {
  const auto n = static_cast<std::size_t>(complex.points_size());
  if (before.size() != n) throw InvalidInput("undo_crossing_moves: one position per point expected");
  std::vector<char> moved_flag(n, 0);
  std::vector<PointId> moved;
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (before[static_cast<std::size_t>(p)] != complex.position(p)) {
      moved_flag[static_cast<std::size_t>(p)] = 1;
      moved.push_back(p);
    }
  if (moved.empty()) return 0;
  // The pairs that crossed before the moves are allowed; the finder starts there.
  MeshSoup soup = soup_by_point_id(complex);
  for (const PointId p : moved) soup.positions[static_cast<std::size_t>(p)] = before[static_cast<std::size_t>(p)];
  std::vector<PatchId> face_patch;  // soup_by_point_id's face order: patch by patch
  if (between_patches_only)
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      for (FaceId f = 0; f < m.faces_size(); ++f)
        if (!m.is_deleted_face(f)) face_patch.push_back(i);
    }
  // Every point stays between where it was before the step and where the step put it.
  const std::vector<Vec3> after = complex.positions();
  PairFinder finder(soup, moved_flag, threads, between_patches_only ? &face_patch : nullptr, false, after);
  const std::vector<Pair> allowed = finder.all_pairs();
  std::vector<Pair> pairs = allowed;
  // A point of a new pair goes half way back, up to `halvings` times, then all the way:
  // most of a useful move survives when a small part of it made the crossing.
  std::vector<int> halved(n, 0);
  undo_new_crossings(complex, soup, finder, allowed, pairs, moved, before, moved_flag, halvings, halved,
                     between_patches_only ? &face_patch : nullptr);
  return static_cast<std::size_t>(std::count_if(halved.begin(), halved.end(), [](int h) { return h > 0; }));
}

std::vector<Vec3> complete_references(const PatchComplex& complex, std::span<const Vec3> reference) {
  const Vec3 none = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  std::vector<Vec3> out(static_cast<std::size_t>(complex.points_size()), none);
  auto given = [&](PointId q) {
    const auto k = static_cast<std::size_t>(q);
    return k < reference.size() && reference[k].allFinite();
  };
  for (PointId p = 0; p < complex.points_size(); ++p)
    if (given(p)) out[static_cast<std::size_t>(p)] = reference[static_cast<std::size_t>(p)];
  for (PointId p = 0; p < complex.points_size(); ++p) {
    if (given(p) || complex.kind(p) == PointKind::Unused) continue;
    Vec3 shift = Vec3::Zero();
    int n = 0;
    for (const PointId q : complex.point_neighbours(p)) {
      if (!given(q)) continue;
      shift += reference[static_cast<std::size_t>(q)] - complex.position(q);
      ++n;
    }
    if (n > 0) out[static_cast<std::size_t>(p)] = complex.position(p) + shift / n;
  }
  return out;
}

UntangleReport untangle_self_intersections(PatchComplex& complex, const MeshRecoveringState& state,
                                           std::span<const Vec3> reference,
                                           const UntangleOptions& options) {
  UntangleReport rep;
  const std::vector<Vec3> ref = complete_references(complex, reference);
  auto has_reference = [&](PointId p) {
    const auto k = static_cast<std::size_t>(p);
    return ref[k].allFinite() && ref[k] != complex.position(p);
  };
  MeshSoup soup = soup_by_point_id(complex);
  std::vector<char> moved(soup.positions.size(), 0);
  for (PointId p = 0; p < complex.points_size(); ++p) moved[static_cast<std::size_t>(p)] = has_reference(p);
  PairFinder finder(soup, std::move(moved), options.threads, nullptr, options.shared_point_pairs);
  auto pairs = finder.all_pairs();
  rep.pairs_before = pairs.size();
  // With undo_new_pairs (sp15b): the points a round may still move, where each was at
  // the round's start, and how often undo_new_crossings halved its move.
  const auto n = static_cast<std::size_t>(complex.points_size());
  std::vector<char> movable(options.undo_new_pairs ? n : 0, 1);
  std::vector<Vec3> start_of_round(options.undo_new_pairs ? n : 0);
  std::vector<int> halved(options.undo_new_pairs ? n : 0, 0);
  for (int round = 0; round < options.rounds && !pairs.empty(); ++round) {
    std::vector<PointId> points;
    for (const auto& [a, b] : pairs)
      for (const FaceId f : {a, b})
        for (const PointId p : soup.triangles[static_cast<std::size_t>(f)])
          if (has_reference(p) && (!options.undo_new_pairs || movable[static_cast<std::size_t>(p)]))
            points.push_back(p);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    if (points.empty()) break;
    // In point order, each half way back when that flips nothing (Gauss-Seidel).
    std::vector<PointId> moved_now;
    for (const PointId p : points) {
      // Half way back, or as far towards it as flips nothing (a shorter step still
      // separates sheets that cross by less than the step).
      const Vec3 half = 0.5 * (complex.position(p) + ref[static_cast<std::size_t>(p)]);
      const Vec3 x = flip_safe_position(complex, state, p, half, options.min_area, options.bisection_steps);
      if (x == complex.position(p)) continue;
      if (options.undo_new_pairs) start_of_round[static_cast<std::size_t>(p)] = complex.position(p);
      complex.set_position(p, x);
      soup.positions[static_cast<std::size_t>(p)] = x;
      ++rep.moves;
      moved_now.push_back(p);
    }
    if (moved_now.empty()) break;
    if (options.undo_new_pairs) {
      const std::vector<Pair> allowed = pairs;  // sorted, as the finder returns them
      rep.moves -= undo_new_crossings(complex, soup, finder, allowed, pairs, moved_now, start_of_round, movable,
                                      options.undo_halvings, halved);
    } else {
      pairs = finder.update(moved_now, pairs);
    }
  }
  rep.pairs_after = pairs.size();
  return rep;
}

Vec3 local_input_normal(const HermiteCollection& input, const Vec3& x, PatchId patch, double r) {
  std::vector<std::int32_t> near;
  const PatchId only[1] = {patch};
  input.gather_indices(x, r, std::span<const PatchId>(only, 1), near);
  Vec3 sum = Vec3::Zero();
  for (const std::int32_t i : near) {
    const HermiteUnit& u = input.units()[static_cast<std::size_t>(i)];
    sum += u.area * u.normal;
  }
  return sum;
}

double fold_cosine(const PatchComplex& complex, const HermiteCollection& input, FaceRef f, double r) {
  const Tri t = complex.face_points(f);
  const Vec3 &a = complex.position(t[0]), &b = complex.position(t[1]), &c = complex.position(t[2]);
  const Vec3 cr = triangle_cross(a, b, c);
  const Vec3 m = local_input_normal(input, triangle_centroid(a, b, c), f.patch, r);
  const double len = cr.norm() * m.norm();
  if (!(len > 0.0)) return 1.0;
  return cr.dot(m) / len;
}

bool is_folded(const PatchComplex& complex, const HermiteCollection& input, FaceRef f, double r) {
  return fold_cosine(complex, input, f, r) < 0.0;
}

UnfoldReport unfold_triangles(PatchComplex& complex, const MeshRecoveringState& state,
                              std::span<const Vec3> reference, const HermiteCollection& input,
                              const UnfoldOptions& options) {
  UnfoldReport rep;
  const double r = options.radius;
  const std::vector<Vec3> ref = complete_references(complex, reference);
  // Faces around p whose cosine with the local input normal is below `min_cos`.
  auto folded_around = [&](PointId p, double min_cos) {
    std::size_t n = 0;
    for_each_face_around(complex, p, [&](FaceRef f, const Tri&) { n += fold_cosine(complex, input, f, r) < min_cos; });
    return n;
  };
  auto all_folded = [&] {
    std::vector<FaceRef> out;
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      for (FaceId f = 0; f < m.faces_size(); ++f)
        if (!m.is_deleted_face(f) && is_folded(complex, input, FaceRef{i, f}, r)) out.push_back(FaceRef{i, f});
    }
    return out;
  };
  std::vector<FaceRef> folded = all_folded();
  rep.folded_before = folded.size();
  // A repair must not make two sheets cross that did not (where four materials meet
  // along a curve, moving a point back towards the input pushed a small patch through
  // its neighbour; issue 7, unseen models): the pairs that cross now are allowed, a
  // round's move that adds one is undone and that point is not moved again.
  std::vector<char> movable(static_cast<std::size_t>(complex.points_size()), 0);
  std::vector<Vec3> start_of_round(static_cast<std::size_t>(complex.points_size()));
  std::vector<int> halved(static_cast<std::size_t>(complex.points_size()), 0);  // no halving here
  MeshSoup soup;
  std::unique_ptr<PairFinder> finder;
  std::vector<Pair> allowed, pairs;
  if (!folded.empty()) {
    for (PointId p = 0; p < complex.points_size(); ++p) {
      const Vec3& x = ref[static_cast<std::size_t>(p)];
      movable[static_cast<std::size_t>(p)] = x.allFinite() && x != complex.position(p);
    }
    soup = soup_by_point_id(complex);
    finder = std::make_unique<PairFinder>(soup, movable, options.threads, nullptr, options.shared_point_pairs);
    allowed = pairs = finder->all_pairs();
  }
  for (int round = 0; round < options.rounds && !folded.empty(); ++round) {
    std::vector<PointId> points;
    for (const FaceRef& f : folded)
      for (const PointId p : complex.face_points(f)) {
        const Vec3& x = ref[static_cast<std::size_t>(p)];
        if (movable[static_cast<std::size_t>(p)] && x != complex.position(p)) points.push_back(p);
      }
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    std::vector<PointId> moved_now;
    for (const PointId p : points) {  // Gauss-Seidel, in point order
      const Vec3 v = complex.position(p);
      start_of_round[static_cast<std::size_t>(p)] = v;
      const Vec3 half = 0.5 * (v + ref[static_cast<std::size_t>(p)]);
      const Vec3 x = repair_safe_position(complex, state, p, half, options.min_area, options.bisection_steps);
      if (x == v) continue;
      const std::size_t before = folded_around(p, 0.0);
      const std::size_t before_margin = folded_around(p, options.repaired_cos);
      complex.set_position(p, x);
      const std::size_t after = folded_around(p, 0.0);
      if (after > before) {
        complex.set_position(p, v);
        continue;
      }
      if (after < before && folded_around(p, options.repaired_cos) < before_margin) {
        // Only as far as needed: the shortest step (binary search) that still leaves
        // fewer triangles around p below repaired_cos, so that a recovered edge loses no
        // more sharpness than the repair needs.
        double lo = 0.0, hi = 1.0;
        for (int s = 0; s < options.bisection_steps; ++s) {
          const double mid = 0.5 * (lo + hi);
          complex.set_position(p, v + mid * (x - v));
          (folded_around(p, 0.0) <= after && folded_around(p, options.repaired_cos) < before_margin ? hi : lo) = mid;
        }
        const Vec3 y = v + hi * (x - v);
        complex.set_position(p, v);
        complex.set_position(p, no_face_gets_worse(complex, state, p, y, options.min_area) ? y : x);
      }
      ++rep.moves;
      moved_now.push_back(p);
    }
    if (moved_now.empty()) break;
    rep.moves -= undo_new_crossings(complex, soup, *finder, allowed, pairs, moved_now, start_of_round, movable,
                                    0, halved);
    if (moved_now.empty()) break;
    // Only the faces around moved points can have changed (the input units are fixed).
    std::vector<FaceRef> touched;
    for (const PointId p : moved_now)
      for_each_face_around(complex, p, [&](FaceRef f, const Tri&) { touched.push_back(f); });
    auto less = [](const FaceRef& a, const FaceRef& b) { return a.patch != b.patch ? a.patch < b.patch : a.face < b.face; };
    auto same = [](const FaceRef& a, const FaceRef& b) { return a.patch == b.patch && a.face == b.face; };
    std::sort(touched.begin(), touched.end(), less);
    touched.erase(std::unique(touched.begin(), touched.end(), same), touched.end());
    std::vector<FaceRef> next;
    for (const FaceRef& f : folded)
      if (!std::binary_search(touched.begin(), touched.end(), f, less)) next.push_back(f);
    for (const FaceRef& f : touched)
      if (is_folded(complex, input, f, r)) next.push_back(f);
    std::sort(next.begin(), next.end(), less);
    folded = std::move(next);
  }
  rep.folded_after = folded.size();
  return rep;
}

}  // namespace whet
