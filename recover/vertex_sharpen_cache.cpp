#include "recover/vertex_sharpen_cache.h"

#include <algorithm>
#include <utility>

namespace whet {

void VertexSharpenCache::prepare(const HermiteCollection& field, double radius, const SharpenFlatCapOptions& cap,
                                 std::size_t points) {
  if (field_ != &field || units_ != field.units().size() || radius_ != radius || !(cap_ == cap)) {
    clear();
    field_ = &field;
    units_ = field.units().size();
    radius_ = radius;
    cap_ = cap;
  }
  if (per_point_.size() < points) per_point_.resize(points);
}

void VertexSharpenCache::compact(std::span<const PointId> point_map) {
  std::vector<MoverSupport> out;
  for (std::size_t i = 0; i < point_map.size() && i < per_point_.size(); ++i) {
    const PointId to = point_map[i];
    if (to == kInvalid) continue;
    if (out.size() <= static_cast<std::size_t>(to)) out.resize(static_cast<std::size_t>(to) + 1);
    out[static_cast<std::size_t>(to)] = std::move(per_point_[i]);
  }
  per_point_ = std::move(out);
}

void VertexSharpenCache::clear() {
  per_point_.clear();
  field_ = nullptr;
  units_ = 0;
  radius_ = 0.0;
}

}  // namespace whet
