// Sharp edges by turn angle, and polyline chaining.
#include "kernel/feature_edges.h"

#include <algorithm>
#include <map>
#include <string>

#include "kernel/errors.h"

namespace whet {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 face_unit_normal(const MeshSoup& soup, FaceId f) {
  const Tri& t = soup.triangles[static_cast<std::size_t>(f)];
  const Vec3& a = soup.positions[static_cast<std::size_t>(t[0])];
  const Vec3& b = soup.positions[static_cast<std::size_t>(t[1])];
  const Vec3& c = soup.positions[static_cast<std::size_t>(t[2])];
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

/// Angle between unit vectors in degrees, accurate near 0 and 180 (atan2 form).
double angle_deg(const Vec3& u, const Vec3& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / kPi;
}

}  // namespace

std::vector<EdgeIncidence> edge_incidence(const MeshSoup& soup) {
  struct Half {
    PointId a, b;
    FaceId f;
  };
  std::vector<Half> halves;
  halves.reserve(3 * soup.triangles.size());
  const auto n = static_cast<std::int64_t>(soup.positions.size());
  for (std::size_t f = 0; f < soup.triangles.size(); ++f) {
    const Tri& t = soup.triangles[f];
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= n)
        throw InvalidInput("triangle " + std::to_string(f) + ": vertex index " +
                           std::to_string(t[k]) + " out of range (" + std::to_string(n) +
                           " points)");
    if (face_unit_normal(soup, static_cast<FaceId>(f)) == Vec3::Zero()) continue;
    for (int k = 0; k < 3; ++k) {
      const PointId a = t[k], b = t[(k + 1) % 3];
      halves.push_back({std::min(a, b), std::max(a, b), static_cast<FaceId>(f)});
    }
  }
  std::sort(halves.begin(), halves.end(), [](const Half& x, const Half& y) {
    return x.a != y.a ? x.a < y.a : x.b != y.b ? x.b < y.b : x.f < y.f;
  });
  std::vector<EdgeIncidence> edges;
  for (std::size_t i = 0; i < halves.size();) {
    EdgeIncidence e{halves[i].a, halves[i].b, {}};
    std::size_t j = i;
    for (; j < halves.size() && halves[j].a == e.a && halves[j].b == e.b; ++j)
      if (e.faces.empty() || e.faces.back() != halves[j].f) e.faces.push_back(halves[j].f);
    edges.push_back(std::move(e));
    i = j;
  }
  return edges;
}

double edge_turn_deg(const MeshSoup& soup, const std::vector<FaceId>& faces) {
  if (faces.size() >= 3) return 180.0;
  if (faces.size() < 2) return 0.0;
  return angle_deg(face_unit_normal(soup, faces[0]), face_unit_normal(soup, faces[1]));
}

std::vector<FeatureEdge> feature_edges(const MeshSoup& soup, const FeatureEdgeOptions& options) {
  if (!(options.angle_deg >= 0.0 && options.angle_deg <= 180.0))
    throw InvalidInput("feature edge angle must be in [0, 180] degrees, got " +
                       std::to_string(options.angle_deg));
  std::vector<FeatureEdge> out;
  for (const EdgeIncidence& e : edge_incidence(soup)) {
    const int nf = static_cast<int>(e.faces.size());
    if (nf < 2) continue;  // boundary edges are not sharp
    if (nf >= 3) {
      if (options.include_nonmanifold) out.push_back({e.a, e.b, 180.0, nf});
      continue;
    }
    const double turn = edge_turn_deg(soup, e.faces);
    if (turn > options.angle_deg) out.push_back({e.a, e.b, turn, nf});
  }
  return out;
}

std::vector<std::vector<PointId>> chain_polylines(const std::vector<FeatureEdge>& edges) {
  // Adjacency: point -> (neighbour, edge index), sorted for determinism.
  std::map<PointId, std::vector<std::pair<PointId, std::size_t>>> adj;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    adj[edges[i].a].push_back({edges[i].b, i});
    adj[edges[i].b].push_back({edges[i].a, i});
  }
  for (auto& [p, list] : adj) std::sort(list.begin(), list.end());
  std::vector<char> used(edges.size(), 0);
  std::vector<std::vector<PointId>> lines;
  auto walk = [&](PointId start, std::size_t first_edge) {
    std::vector<PointId> line{start};
    PointId cur = start;
    std::size_t e = first_edge;
    while (true) {
      used[e] = 1;
      const PointId next = edges[e].a == cur ? edges[e].b : edges[e].a;
      line.push_back(next);
      cur = next;
      const auto& list = adj[cur];
      if (list.size() != 2) break;  // chain end or junction
      std::size_t cont = edges.size();
      for (const auto& [nb, ei] : list)
        if (!used[ei]) cont = ei;
      if (cont == edges.size()) break;  // closed loop finished
      e = cont;
    }
    lines.push_back(std::move(line));
  };
  // Open chains first: start at points whose edge count is not two.
  for (const auto& [p, list] : adj) {
    if (list.size() == 2) continue;
    for (const auto& [nb, ei] : list)
      if (!used[ei]) walk(p, ei);
  }
  // What remains are closed loops of degree-two points.
  for (const auto& [p, list] : adj)
    for (const auto& [nb, ei] : list)
      if (!used[ei]) walk(p, ei);
  return lines;
}

double total_length(const MeshSoup& soup, const std::vector<FeatureEdge>& edges) {
  double sum = 0.0;
  for (const FeatureEdge& e : edges)
    sum += (soup.positions[static_cast<std::size_t>(e.a)] -
            soup.positions[static_cast<std::size_t>(e.b)])
               .norm();
  return sum;
}

}  // namespace whet
