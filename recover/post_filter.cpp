// Post-filter with mollified normals. See recover/post_filter.h.
#include "recover/post_filter.h"

#include <algorithm>
#include <string>
#include <vector>

#include "kernel/errors.h"
#include "kernel/measures.h"
#include "kernel/parallel.h"
#include "kernel/spatial_grid.h"
#include "recover/hermite.h"

namespace whet {
namespace {

// Per (patch, face): the unit normal averaged `iterations` times (Jacobi) over the faces
// of the same patch with centroids within `radius` and normals within acos(min_cos).
std::vector<std::vector<Vec3>> mollified_normals(const PatchComplex& complex, double radius,
                                                 double min_cos, int iterations) {
  std::vector<std::vector<Vec3>> normal(static_cast<std::size_t>(complex.num_patches()));
  std::vector<std::vector<double>> area(normal.size());
  std::vector<std::vector<Vec3>> centroid(normal.size());
  for (PatchId i = 0; i < complex.num_patches(); ++i) {
    const PatchMesh& m = complex.patch(i);
    const auto n = static_cast<std::size_t>(m.faces_size());
    normal[static_cast<std::size_t>(i)].assign(n, Vec3::Zero());
    area[static_cast<std::size_t>(i)].assign(n, 0.0);
    centroid[static_cast<std::size_t>(i)].assign(n, Vec3::Zero());
    for (FaceId f = 0; f < m.faces_size(); ++f) {
      if (m.is_deleted_face(f)) continue;
      const HermiteUnit u = make_hermite_unit(complex, FaceRef{i, f});
      normal[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] = u.normal;
      area[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] = u.area;
      centroid[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] = u.center;
    }
  }
  if (iterations == 0) return normal;
  const SpatialGrid grid(complex, radius);
  std::vector<FaceRef> near;
  for (int it = 0; it < iterations; ++it) {
    std::vector<std::vector<Vec3>> next = normal;
    for (PatchId i = 0; i < complex.num_patches(); ++i) {
      const PatchMesh& m = complex.patch(i);
      const PatchId only[1] = {i};
      for (FaceId f = 0; f < m.faces_size(); ++f) {
        const Vec3& nf = normal[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)];
        if (m.is_deleted_face(f) || nf.isZero(0.0)) continue;
        near.clear();
        grid.faces_with_centroid_within(complex, centroid[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)],
                                        radius, near, only);
        Vec3 sum = Vec3::Zero();
        for (const FaceRef g : near) {
          const Vec3& ng = normal[static_cast<std::size_t>(g.patch)][static_cast<std::size_t>(g.face)];
          if (ng.dot(nf) > min_cos)
            sum += area[static_cast<std::size_t>(g.patch)][static_cast<std::size_t>(g.face)] * ng;
        }
        if (sum.squaredNorm() > 0.0)
          next[static_cast<std::size_t>(i)][static_cast<std::size_t>(f)] = sum.normalized();
      }
    }
    normal.swap(next);
  }
  return normal;
}

}  // namespace

PostFilterReport post_filter_pass(PatchComplex& complex, std::span<const char> move_mask,
                                  const PostFilterOptions& options) {
  check_bilateral_params(options.params);
  const std::size_t n = static_cast<std::size_t>(complex.points_size());
  if (move_mask.size() != n)
    throw InvalidInput("post_filter_pass: move_mask has " + std::to_string(move_mask.size()) +
                       " entries, the complex has " + std::to_string(n) + " points");
  if (options.mollification_passes < 0)
    throw InvalidInput("PostFilterOptions.mollification_passes must be >= 0");
  if (!(options.mollification_cos >= -1.0 && options.mollification_cos <= 1.0))
    throw InvalidInput("PostFilterOptions.mollification_cos must be in [-1, 1]");

  const double radius = 2.0 * options.params.sigma_c;
  const std::vector<std::vector<Vec3>> normal =
      mollified_normals(complex, radius, options.mollification_cos, options.mollification_passes);

  const SpatialGrid grid(complex, radius);
  std::vector<PointId> selected;
  for (std::size_t p = 0; p < n; ++p)
    if (move_mask[p] && !complex.users(static_cast<PointId>(p)).empty())
      selected.push_back(static_cast<PointId>(p));
  std::vector<Vec3> predicted(selected.size());
  // Each prediction reads the positions before the pass and writes its own slot, so the
  // result does not depend on the thread count.
  parallel_for(selected.size(), options.threads, [&](std::size_t begin, std::size_t end) {
    std::vector<FaceRef> faces;
    std::vector<HermiteUnit> units;
    for (std::size_t k = begin; k < end; ++k) {
      const PointId p = selected[k];
      faces.clear();
      support_faces(complex, grid, p, radius, faces);
      units.clear();
      for (const FaceRef f : faces) {
        HermiteUnit u = make_hermite_unit(complex, f);
        u.normal = normal[static_cast<std::size_t>(f.patch)][static_cast<std::size_t>(f.face)];
        units.push_back(u);
      }
      predicted[k] = bilateral_predict(complex.position(p), units, options.params);
    }
  });

  PostFilterReport rep;
  double total = 0.0;
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const PointId p = selected[k];
    const double d = (predicted[k] - complex.position(p)).norm();
    if (d > 0.0) ++rep.moved;
    total += d;
    rep.max_displacement = std::max(rep.max_displacement, d);
    complex.set_position(p, predicted[k]);
  }
  if (!selected.empty()) rep.mean_displacement = total / static_cast<double>(selected.size());
  return rep;
}

}  // namespace whet
