#include "kernel/marching_cubes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "kernel/errors.h"

namespace whet {

namespace {

// ---- cube tables, built once ------------------------------------------------------------
// Corner c = dx + 2 dy + 4 dz. Edge e joins corners edge_corner[e][0] < edge_corner[e][1]
// which differ in bit edge_axis[e]. Face f = 2 * axis + side lists its corners
// counter-clockwise seen from outside the cube (along the outward normal).
struct CubeTables {
  int edge_corner[12][2];
  int edge_axis[12];
  int corner_edge[8][8];  // edge joining two corners, or -1
  int face_corner[6][4];
  int face_edge[6][4];    // edge between face_corner[m] and face_corner[m+1]
  bool share_face[12][12];

  CubeTables() {
    int e = 0;
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b) corner_edge[a][b] = -1;
    for (int c = 0; c < 8; ++c)
      for (int axis = 0; axis < 3; ++axis)
        if (!(c & (1 << axis))) {
          edge_corner[e][0] = c;
          edge_corner[e][1] = c | (1 << axis);
          edge_axis[e] = axis;
          corner_edge[c][c | (1 << axis)] = corner_edge[c | (1 << axis)][c] = e;
          ++e;
        }
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        const int f = 2 * axis + side;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        // (u, w) = (0,0),(1,0),(1,1),(0,1) is counter-clockwise about +axis.
        static constexpr int ccw[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
        for (int m = 0; m < 4; ++m) {
          const int mm = side ? m : (4 - m) % 4;  // reversed for the -axis face
          face_corner[f][m] = (side << axis) | (ccw[mm][0] << u) | (ccw[mm][1] << w);
        }
        for (int m = 0; m < 4; ++m)
          face_edge[f][m] = corner_edge[face_corner[f][m]][face_corner[f][(m + 1) % 4]];
      }
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) share_face[a][b] = false;
    for (int f = 0; f < 6; ++f)
      for (int m = 0; m < 4; ++m)
        for (int n = 0; n < 4; ++n) share_face[face_edge[f][m]][face_edge[f][n]] = true;
  }
};

const CubeTables& tables() {
  static const CubeTables t;
  return t;
}

constexpr double kOutsideValue = 1e300;  // the virtual layer around the grid

class Extractor {
 public:
  Extractor(const ScalarGrid& field, double iso, const MarchingCubesOptions& options)
      : field_(field), iso_(iso), opt_(options) {
    pad_ = options.close_at_border ? 1 : 0;
    for (int a = 0; a < 3; ++a) pdims_[a] = field.spec.dims[a] + 2 * pad_;
  }

  MeshSoup run(MarchingCubesReport* report) {
    find_crossings();
    find_cubes();
    for (std::uint64_t cube : cubes_) polygonise(cube);
    if (report) {
      report->crossed_edges = keys_.size();
      report->ambiguous_faces = ambiguous_;
      report->triangles = out_.triangles.size();
      report->centroid_fans = centroid_fans_;
    }
    out_.patches = {opt_.patch};
    out_.triangle_patch.assign(out_.triangles.size(), 0);
    if (!opt_.weld) unweld();
    return std::move(out_);
  }

 private:
  // Shifted value f - iso at padded node (I, J, K); the padding layer is outside.
  double value(int I, int J, int K) const {
    const int i = I - pad_, j = J - pad_, k = K - pad_;
    if (!field_.spec.contains(i, j, k)) return kOutsideValue;
    return field_.values[field_.spec.index(i, j, k)] - iso_;
  }
  std::uint64_t pindex(int I, int J, int K) const {
    return std::uint64_t(I) + std::uint64_t(pdims_[0]) * (std::uint64_t(J) + std::uint64_t(pdims_[1]) * std::uint64_t(K));
  }
  static bool inside(double v) { return v < 0.0; }

  // Pass 1: every grid edge with a sign change gets a vertex, keys in increasing order.
  void find_crossings() {
    const double h = field_.spec.spacing;
    const double lo = opt_.min_edge_fraction, hi = 1.0 - opt_.min_edge_fraction;
    for (int K = 0; K < pdims_[2]; ++K)
      for (int J = 0; J < pdims_[1]; ++J)
        for (int I = 0; I < pdims_[0]; ++I) {
          const double v0 = value(I, J, K);
          const bool in0 = inside(v0);
          const int nb[3][3] = {{I + 1, J, K}, {I, J + 1, K}, {I, J, K + 1}};
          for (int a = 0; a < 3; ++a) {
            if (nb[a][a] >= pdims_[a]) continue;
            const double v1 = value(nb[a][0], nb[a][1], nb[a][2]);
            if (inside(v1) == in0) continue;
            // Crossing parameter from node 0 towards node 1, kept off the nodes.
            double t = v0 / (v0 - v1);
            if (!(t >= lo)) t = lo;
            if (t > hi) t = hi;
            Vec3 p = field_.spec.node(I - pad_, J - pad_, K - pad_);
            p[a] += t * h;
            keys_.push_back(pindex(I, J, K) * 3 + std::uint64_t(a));
            out_.positions.push_back(p);
          }
        }
  }

  std::int32_t vertex_of(std::uint64_t key) const {
    auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
    return std::int32_t(it - keys_.begin());  // present by construction
  }

  // Pass 2: the cubes around crossed edges (each crossed edge touches up to four).
  void find_cubes() {
    cubes_.reserve(keys_.size() * 2);
    for (std::uint64_t key : keys_) {
      const int a = int(key % 3);
      std::uint64_t n = key / 3;
      const int I = int(n % std::uint64_t(pdims_[0]));
      n /= std::uint64_t(pdims_[0]);
      const int J = int(n % std::uint64_t(pdims_[1]));
      const int K = int(n / std::uint64_t(pdims_[1]));
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      for (int du = -1; du <= 0; ++du)
        for (int dw = -1; dw <= 0; ++dw) {
          int c[3] = {I, J, K};
          c[u] += du;
          c[w] += dw;
          bool ok = true;
          for (int b = 0; b < 3; ++b) ok = ok && c[b] >= 0 && c[b] + 1 < pdims_[b];
          if (ok) cubes_.push_back(pindex(c[0], c[1], c[2]));
        }
    }
    std::sort(cubes_.begin(), cubes_.end());
    cubes_.erase(std::unique(cubes_.begin(), cubes_.end()), cubes_.end());
  }

  void polygonise(std::uint64_t cube) {
    const CubeTables& T = tables();
    std::uint64_t n = cube;
    const int I = int(n % std::uint64_t(pdims_[0]));
    n /= std::uint64_t(pdims_[0]);
    const int J = int(n % std::uint64_t(pdims_[1]));
    const int K = int(n / std::uint64_t(pdims_[1]));
    double v[8];
    bool in[8];
    for (int c = 0; c < 8; ++c) {
      v[c] = value(I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1));
      in[c] = inside(v[c]);
    }
    // Segments on the six faces: exit (inside -> outside going counter-clockwise) to entry.
    int next[12];
    for (int e = 0; e < 12; ++e) next[e] = -1;
    for (int f = 0; f < 6; ++f) {
      const int* fc = T.face_corner[f];
      int exits[2], entries[2], ne = 0, nn = 0;  // positions m on the face loop
      for (int m = 0; m < 4; ++m) {
        const bool a = in[fc[m]], b = in[fc[(m + 1) % 4]];
        if (a && !b) exits[ne++] = m;
        if (!a && b) entries[nn++] = m;
      }
      if (ne == 0) continue;
      if (ne == 1) {
        next[T.face_edge[f][exits[0]]] = T.face_edge[f][entries[0]];
        continue;
      }
      // Ambiguous face: the inside corners are a diagonal. Asymptotic decider: the
      // bilinear saddle value (v0 v2 - v1 v3) / (v0 + v2 - v1 - v3) is inside (< 0)
      // exactly when the product of the inside diagonal exceeds the outside one.
      ++ambiguous_;
      const int m0 = exits[0];  // fc[m0] and fc[m0 + 2] are the inside corners
      const double pin = v[fc[m0]] * v[fc[(m0 + 2) % 4]];
      const double pout = v[fc[(m0 + 1) % 4]] * v[fc[(m0 + 3) % 4]];
      const bool connected = pin > pout;
      for (int x = 0; x < 2; ++x) {
        const int m = exits[x];
        const int to = connected ? (m + 1) % 4 : (m + 3) % 4;
        next[T.face_edge[f][m]] = T.face_edge[f][to];
      }
    }
    // Chain the segments into closed loops and triangulate each.
    bool used[12] = {};
    for (int start = 0; start < 12; ++start) {
      if (next[start] < 0 || used[start]) continue;
      int loop[12], len = 0;
      for (int e = start; !used[e]; e = next[e]) {
        used[e] = true;
        loop[len++] = e;
      }
      emit_loop(I, J, K, loop, len);
    }
  }

  std::uint64_t edge_key(int I, int J, int K, int e) const {
    const CubeTables& T = tables();
    const int c = T.edge_corner[e][0];
    return pindex(I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1)) * 3 +
           std::uint64_t(T.edge_axis[e]);
  }

  // The loop runs exit -> entry, i.e. clockwise seen from the outside: triangles are
  // emitted reversed so that they are counter-clockwise seen from outside.
  void add_triangle(std::int32_t a, std::int32_t b, std::int32_t c) {
    out_.triangles.push_back(Tri{a, c, b});
  }

  void emit_loop(int I, int J, int K, const int* loop, int len) {
    const CubeTables& T = tables();
    std::int32_t vid[12];
    Vec3 p[12];
    for (int m = 0; m < len; ++m) {
      vid[m] = vertex_of(edge_key(I, J, K, loop[m]));
      p[m] = out_.positions[std::size_t(vid[m])];
    }
    if (len == 3) {
      add_triangle(vid[0], vid[1], vid[2]);
      return;
    }
    // Newell normal of the loop (in loop order).
    Vec3 nrm = Vec3::Zero();
    for (int m = 0; m < len; ++m) nrm += p[m].cross(p[(m + 1) % len]);
    const double nn = nrm.norm();
    if (nn > 0) nrm /= nn;
    auto quality = [&](int a, int b, int c) {
      const Vec3 cr = (p[b] - p[a]).cross(p[c] - p[a]);
      const double l2 = (p[b] - p[a]).squaredNorm() + (p[c] - p[b]).squaredNorm() + (p[a] - p[c]).squaredNorm();
      if (!(l2 > 0)) return -1.0;
      return 2.0 * std::sqrt(3.0) * cr.dot(nrm) / l2;  // 1 for equilateral, < 0 when folded
    };
    // A chord joining two points on a common cube face but not consecutive on the loop
    // could also be chosen by the neighbouring cube: forbidden (keeps edges two-manifold).
    auto chord_ok = [&](int a, int b) {
      if (b - a == 1 || (a == 0 && b == len - 1)) return true;
      return !T.share_face[loop[a]][loop[b]];
    };
    // Max-min quality triangulation of the polygon by dynamic programming.
    constexpr double kNone = -std::numeric_limits<double>::infinity();
    double best[12][12];
    int split[12][12];
    for (int a = 0; a < 12; ++a)
      for (int b = 0; b < 12; ++b) {
        best[a][b] = kNone;
        split[a][b] = -1;
      }
    for (int a = 0; a + 1 < len; ++a) best[a][a + 1] = std::numeric_limits<double>::infinity();
    for (int gap = 2; gap < len; ++gap)
      for (int a = 0; a + gap < len; ++a) {
        const int b = a + gap;
        if (!chord_ok(a, b)) continue;
        for (int k = a + 1; k < b; ++k) {
          if (best[a][k] == kNone || best[k][b] == kNone) continue;
          const double q = std::min({best[a][k], best[k][b], quality(a, k, b)});
          if (q > best[a][b]) {
            best[a][b] = q;
            split[a][b] = k;
          }
        }
      }
    if (best[0][len - 1] != kNone) {
      emit_split(vid, split, 0, len - 1);
      return;
    }
    // No admissible chord set: fan around a new vertex at the loop's centroid.
    Vec3 centre = Vec3::Zero();
    for (int m = 0; m < len; ++m) centre += p[m];
    centre /= double(len);
    const auto cv = std::int32_t(out_.positions.size());
    out_.positions.push_back(centre);
    ++centroid_fans_;
    for (int m = 0; m < len; ++m) add_triangle(cv, vid[m], vid[(m + 1) % len]);
  }

  void emit_split(const std::int32_t* vid, int (*split)[12], int a, int b) {
    if (b - a < 2) return;
    const int k = split[a][b];
    add_triangle(vid[a], vid[k], vid[b]);
    emit_split(vid, split, a, k);
    emit_split(vid, split, k, b);
  }

  void unweld() {
    std::vector<Vec3> positions;
    positions.reserve(out_.triangles.size() * 3);
    for (Tri& t : out_.triangles)
      for (auto& v : t) {
        positions.push_back(out_.positions[std::size_t(v)]);
        v = std::int32_t(positions.size() - 1);
      }
    out_.positions = std::move(positions);
  }

  const ScalarGrid& field_;
  double iso_;
  MarchingCubesOptions opt_;
  int pad_ = 0;
  int pdims_[3] = {0, 0, 0};
  std::vector<std::uint64_t> keys_;
  std::vector<std::uint64_t> cubes_;
  std::size_t ambiguous_ = 0;
  std::size_t centroid_fans_ = 0;
  MeshSoup out_;
};

}  // namespace

MeshSoup marching_cubes(const ScalarGrid& field, double iso, const MarchingCubesOptions& options,
                        MarchingCubesReport* report) {
  check_scalar_grid(field, "marching_cubes: field");
  if (!std::isfinite(iso)) throw InvalidInput("marching_cubes: iso-value is not finite");
  if (!(options.min_edge_fraction > 0.0 && options.min_edge_fraction < 0.5))
    throw InvalidInput("marching_cubes: min_edge_fraction must be in (0, 0.5)");
  Extractor ex(field, iso, options);
  MeshSoup out = ex.run(report);
  if (out.positions.size() > std::size_t(std::numeric_limits<std::int32_t>::max()))
    throw InvalidInput("marching_cubes: more than 2^31 vertices");
  return out;
}

}  // namespace whet
