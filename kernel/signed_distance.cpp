#include "kernel/signed_distance.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <thread>
#include <vector>

#include "kernel/errors.h"
#include "kernel/parallel.h"

namespace whet {

namespace {

constexpr double kInvFourPi = 0.079577471545947667884;  // 1 / (4 pi)

// Squared distance from p to the closed triangle abc (Ericson, Real-Time Collision
// Detection, 5.1.5: Voronoi regions of vertices, edges and face).
double point_triangle_distance2(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.squaredNorm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.squaredNorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return (ap - v * ab).squaredNorm();
  }
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.squaredNorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return (ap - w * ac).squaredNorm();
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return (bp - w * (c - b)).squaredNorm();
  }
  const double denom = 1.0 / (va + vb + vc);
  const double v = vb * denom, w = vc * denom;
  return (ap - ab * v - ac * w).squaredNorm();
}

// Signed solid angle of triangle abc seen from q, divided by 4 pi (Van Oosterom and
// Strackee 1983); positive when q is on the back side of the CCW triangle.
double triangle_winding(const Vec3& q, const Vec3& a0, const Vec3& b0, const Vec3& c0) {
  const Vec3 a = a0 - q, b = b0 - q, c = c0 - q;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2.0 * std::atan2(num, den) * kInvFourPi;
}

struct Triangle {
  Vec3 a, b, c;
};

// Bounding-volume hierarchy with first-order (dipole) expansions for the fast winding
// number of Barill, Dickson, Schmidt, Levin and Jacobson, SIGGRAPH 2018.
class WindingTree {
 public:
  explicit WindingTree(const std::vector<Triangle>& tris, double beta) : tris_(tris), beta_(beta) {
    order_.resize(tris.size());
    std::iota(order_.begin(), order_.end(), 0);
    centroid_.resize(tris.size());
    for (std::size_t t = 0; t < tris.size(); ++t)
      centroid_[t] = (tris[t].a + tris[t].b + tris[t].c) / 3.0;
    if (!tris.empty()) {
      nodes_.reserve(4 * tris.size() / kLeafSize + 2);
      nodes_.emplace_back();
      build(0, 0, int(tris.size()));
    }
  }

  double winding(const Vec3& q) const {
    if (nodes_.empty()) return 0.0;
    double w = 0.0;
    int stack[128];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& n = nodes_[std::size_t(stack[--top])];
      const Vec3 d = n.centre - q;
      const double d2 = d.squaredNorm();
      if (d2 > beta_ * beta_ * n.radius2) {
        w += n.area_normal.dot(d) * kInvFourPi / (d2 * std::sqrt(d2));
        continue;
      }
      if (n.left < 0) {
        for (int m = n.begin; m < n.end; ++m) {
          const Triangle& t = tris_[std::size_t(order_[std::size_t(m)])];
          w += triangle_winding(q, t.a, t.b, t.c);
        }
        continue;
      }
      stack[top++] = n.left;
      stack[top++] = n.left + 1;  // right child is stored next to the left one
    }
    return w;
  }

 private:
  struct Node {
    Vec3 centre = Vec3::Zero();       // area-weighted centroid
    Vec3 area_normal = Vec3::Zero();  // sum of area * unit normal
    double radius2 = 0.0;             // squared radius of the ball around centre
    int left = -1;                    // child pair (left, left + 1) or -1 for a leaf
    int begin = 0, end = 0;           // range of order_ (leaves)
  };

  // Fills slot `slot` with the node of order_[begin, end) and builds its children.
  void build(int slot, int begin, int end) {
    Node n;
    n.begin = begin;
    n.end = end;
    double area = 0.0;
    Vec3 weighted = Vec3::Zero(), mean = Vec3::Zero();
    for (int m = begin; m < end; ++m) {
      const std::size_t t = std::size_t(order_[std::size_t(m)]);
      const Vec3 an = 0.5 * (tris_[t].b - tris_[t].a).cross(tris_[t].c - tris_[t].a);
      const double ar = an.norm();
      n.area_normal += an;
      weighted += ar * centroid_[t];
      mean += centroid_[t];
      area += ar;
    }
    n.centre = area > 0 ? Vec3(weighted / area) : Vec3(mean / double(end - begin));
    for (int m = begin; m < end; ++m) {
      const Triangle& t = tris_[std::size_t(order_[std::size_t(m)])];
      n.radius2 = std::max({n.radius2, (t.a - n.centre).squaredNorm(),
                            (t.b - n.centre).squaredNorm(), (t.c - n.centre).squaredNorm()});
    }
    nodes_[std::size_t(slot)] = n;
    if (end - begin <= kLeafSize) return;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int m = begin; m < end; ++m) {
      lo = lo.cwiseMin(centroid_[std::size_t(order_[std::size_t(m)])]);
      hi = hi.cwiseMax(centroid_[std::size_t(order_[std::size_t(m)])]);
    }
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    const int mid = (begin + end) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int x, int y) {
                       const double cx = centroid_[std::size_t(x)][axis], cy = centroid_[std::size_t(y)][axis];
                       return cx < cy || (cx == cy && x < y);
                     });
    const int left = int(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[std::size_t(slot)].left = left;
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  static constexpr int kLeafSize = 8;
  const std::vector<Triangle>& tris_;
  double beta_;
  std::vector<int> order_;
  std::vector<Vec3> centroid_;
  std::vector<Node> nodes_;
};

/// body(begin, end) on sub-ranges of [0, count) (kernel/parallel.h); results must not
/// depend on the split. At least `min_grain` items per range.
template <class F>
void run_parallel(int threads, std::size_t count, F&& body, std::size_t min_grain = 1024) {
  whet::parallel_for(count, threads, std::forward<F>(body), min_grain);
}

}  // namespace

double winding_number_exact(const MeshSoup& mesh, const Vec3& q) {
  double w = 0.0;
  for (const Tri& t : mesh.triangles)
    w += triangle_winding(q, mesh.positions[std::size_t(t[0])], mesh.positions[std::size_t(t[1])],
                          mesh.positions[std::size_t(t[2])]);
  return w;
}

ScalarGrid signed_distance_grid(const MeshSoup& mesh, const GridSpec& spec,
                                const SignedDistanceOptions& options, SignedDistanceReport* report) {
  const auto t_start = std::chrono::steady_clock::now();
  check_grid_spec(spec, "signed_distance_grid: grid");
  if (!(options.band_cells >= 1.0) || !std::isfinite(options.band_cells))
    throw InvalidInput("signed_distance_grid: band_cells must be >= 1");
  if (!(options.sign_band_cells >= 1.0 && options.sign_band_cells <= options.band_cells))
    throw InvalidInput("signed_distance_grid: sign_band_cells must be in [1, band_cells]");
  if (!(options.winding_beta > 1.0) || !std::isfinite(options.winding_beta))
    throw InvalidInput("signed_distance_grid: winding_beta must be > 1");
  if (mesh.triangles.empty()) throw InvalidInput("signed_distance_grid: the mesh has no triangles");
  for (std::size_t p = 0; p < mesh.positions.size(); ++p)
    if (!mesh.positions[p].allFinite())
      throw InvalidInput("signed_distance_grid: position " + std::to_string(p) + " is not finite");
  std::vector<Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Tri& t = mesh.triangles[f];
    for (int c = 0; c < 3; ++c)
      if (t[std::size_t(c)] < 0 || std::size_t(t[std::size_t(c)]) >= mesh.positions.size())
        throw InvalidInput("signed_distance_grid: triangle " + std::to_string(f) +
                           " has vertex index " + std::to_string(t[std::size_t(c)]) +
                           " out of range");
    const Triangle tr{mesh.positions[std::size_t(t[0])], mesh.positions[std::size_t(t[1])],
                      mesh.positions[std::size_t(t[2])]};
    if ((tr.b - tr.a).cross(tr.c - tr.a).squaredNorm() > 0.0) tris.push_back(tr);
  }
  if (tris.empty()) throw InvalidInput("signed_distance_grid: every triangle is degenerate");

  int threads = options.threads > 0 ? options.threads : int(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, 64));
  const double h = spec.spacing;
  const int nx = spec.dims[0], ny = spec.dims[1], nz = spec.dims[2];
  const std::size_t count = spec.num_nodes();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist2(count, inf);
  std::vector<std::int32_t> closest(count, -1);

  // 1. Exact distances in the band: each triangle visits the nodes of its bounding box
  //    grown by the band. Threads own slabs of z, triangles are visited in order and a
  //    strictly smaller distance wins, so ties go to the lowest triangle index.
  const double band = options.band_cells * h;
  // Slabs of z (a few per thread): every slab scans the triangle list (a cheap box
  // test each) and owns its nodes. Before: a 1024-item minimum made this loop serial.
  run_parallel(threads, std::size_t(nz), [&](std::size_t z0, std::size_t z1) {
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const Triangle& tr = tris[t];
      const Vec3 lo = tr.a.cwiseMin(tr.b).cwiseMin(tr.c) - Vec3::Constant(band) - spec.origin;
      const Vec3 hi = tr.a.cwiseMax(tr.b).cwiseMax(tr.c) + Vec3::Constant(band) - spec.origin;
      int r0[3], r1[3];
      for (int a = 0; a < 3; ++a) {
        r0[a] = std::max(0, int(std::ceil(lo[a] / h)));
        r1[a] = std::min(spec.dims[std::size_t(a)] - 1, int(std::floor(hi[a] / h)));
      }
      r0[2] = std::max(r0[2], int(z0));
      r1[2] = std::min(r1[2], int(z1) - 1);
      for (int k = r0[2]; k <= r1[2]; ++k)
        for (int j = r0[1]; j <= r1[1]; ++j)
          for (int i = r0[0]; i <= r1[0]; ++i) {
            const std::size_t n = spec.index(i, j, k);
            const double d2 = point_triangle_distance2(spec.node(i, j, k), tr.a, tr.b, tr.c);
            if (d2 < dist2[n]) {
              dist2[n] = d2;
              closest[n] = std::int32_t(t);
            }
          }
    }
  }, std::max<std::size_t>(1, std::size_t(nz) / std::size_t(4 * threads)));
  const auto t_band = std::chrono::steady_clock::now();
  const double band2 = band * band;
  const double sign_band2 = std::pow(options.sign_band_cells * h, 2);
  std::vector<std::uint32_t> queue;
  queue.reserve(count);
  std::size_t exact = 0;
  std::vector<std::uint8_t> is_exact(count, 0);
  for (std::size_t n = 0; n < count; ++n) {
    if (dist2[n] <= band2) {
      is_exact[n] = 1;
      ++exact;
    }
    if (dist2[n] <= sign_band2) queue.push_back(std::uint32_t(n));
  }

  // 2. Sign of the nodes near the surface from the generalised winding number.
  std::vector<std::int8_t> sign(count, 0);
  const WindingTree tree(tris, options.winding_beta);
  const std::size_t winding_nodes = queue.size();
  run_parallel(threads, queue.size(), [&](std::size_t b, std::size_t e) {
    for (std::size_t m = b; m < e; ++m) {
      const std::size_t n = queue[m];
      const int i = int(n % std::size_t(nx)), j = int((n / std::size_t(nx)) % std::size_t(ny)),
                k = int(n / (std::size_t(nx) * std::size_t(ny)));
      sign[n] = tree.winding(spec.node(i, j, k)) > 0.5 ? -1 : 1;
    }
  });
  if (queue.empty()) {
    // The surface is far from every node: one winding number decides, and node 0 gets
    // its exact distance to seed the propagation.
    const Vec3 p0 = spec.node(0, 0, 0);
    sign[0] = tree.winding(p0) > 0.5 ? -1 : 1;
    for (std::size_t t = 0; t < tris.size(); ++t) {
      const double d2 = point_triangle_distance2(p0, tris[t].a, tris[t].b, tris[t].c);
      if (d2 < dist2[0]) {
        dist2[0] = d2;
        closest[0] = std::int32_t(t);
      }
    }
    queue.push_back(0);
  }

  const auto t_winding = std::chrono::steady_clock::now();
  // 3. Breadth-first propagation from the sign band over the 6-neighbour graph: every
  //    other node takes the sign of the first node that reaches it (the band separates
  //    inside from outside, so only cracks let the two fronts meet), and nodes outside
  //    the distance band take the closer of their neighbours' closest triangles.
  const std::int64_t stride[3] = {1, nx, std::int64_t(nx) * ny};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t n = queue[head];
    const int c[3] = {int(n % std::size_t(nx)), int((n / std::size_t(nx)) % std::size_t(ny)),
                      int(n / (std::size_t(nx) * std::size_t(ny)))};
    const std::int32_t tri = closest[n];
    for (int a = 0; a < 3; ++a)
      for (int s = -1; s <= 1; s += 2) {
        const int cn = c[a] + s;
        if (cn < 0 || cn >= spec.dims[std::size_t(a)]) continue;
        const std::size_t m = std::size_t(std::int64_t(n) + s * stride[a]);
        if (!is_exact[m] && tri >= 0 && closest[m] != tri) {
          int cm[3] = {c[0], c[1], c[2]};
          cm[a] = cn;
          const Triangle& tr = tris[std::size_t(tri)];
          const double d2 = point_triangle_distance2(spec.node(cm[0], cm[1], cm[2]), tr.a, tr.b, tr.c);
          if (d2 < dist2[m]) {
            dist2[m] = d2;
            closest[m] = tri;
          }
        }
        if (sign[m] == 0) {
          sign[m] = sign[n];
          queue.push_back(std::uint32_t(m));
        }
      }
  }

  const auto t_propagate = std::chrono::steady_clock::now();
  ScalarGrid out;
  out.spec = spec;
  out.values = std::move(dist2);
  std::size_t inside = 0;
  for (std::size_t n = 0; n < count; ++n) {
    out.values[n] = std::sqrt(out.values[n]) * double(sign[n]);
    if (sign[n] < 0) ++inside;
  }
  if (report) {
    report->exact_nodes = exact;
    report->winding_nodes = winding_nodes;
    report->inside_nodes = inside;
    report->triangles = tris.size();
    report->band_seconds = std::chrono::duration<double>(t_band - t_start).count();
    report->winding_seconds = std::chrono::duration<double>(t_winding - t_band).count();
    report->propagate_seconds = std::chrono::duration<double>(t_propagate - t_winding).count();
    report->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  }
  return out;
}

}  // namespace whet
