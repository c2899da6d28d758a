// Stage: scene. See triangle_origin.h.
#include "renderer/scene/triangle_origin.h"

#include <algorithm>

namespace zbuf {

TriangleOrigins::TriangleOrigins(const Scene& scene, const TessellationOptions& options) {
  for (const Object& object : scene.objects) {
    ObjectRange range;
    range.first = total_;
    range.name = object.name;
    if (std::holds_alternative<Sphere>(object.shape)) {
      range.sphere = true;
      const std::uint64_t slices = std::max(options.sphereSlices, 3), stacks = std::max(options.sphereStacks, 2);
      total_ += 2 * slices * (stacks - 1);
    } else {
      const PolySet& ps = std::get<PolySet>(object.shape);
      range.polygonFirst.reserve(ps.polygonCount());
      for (std::size_t p = 0; p < ps.polygonCount(); ++p) {
        range.polygonFirst.push_back(std::uint32_t(total_));
        const std::uint64_t k = ps.polygonStart[p + 1] - ps.polygonStart[p];
        if (k >= 3) total_ += k - 2;
      }
    }
    objects_.push_back(std::move(range));
  }
}

std::optional<TriangleOrigin> TriangleOrigins::find(std::uint32_t triangle) const {
  if (triangle >= total_) return std::nullopt;
  // The last object starting at or before the triangle (objects without triangles share
  // their first index with the next one, so take the last such).
  auto obj = std::upper_bound(objects_.begin(), objects_.end(), std::uint64_t(triangle),
                              [](std::uint64_t t, const ObjectRange& r) { return t < r.first; });
  --obj;
  TriangleOrigin o;
  o.object = std::size_t(obj - objects_.begin());
  o.objectName = obj->name;
  o.sphere = obj->sphere;
  if (obj->sphere) {
    o.triangleInPolygon = std::uint32_t(triangle - obj->first);
    return o;
  }
  auto poly = std::upper_bound(obj->polygonFirst.begin(), obj->polygonFirst.end(), triangle);
  --poly;
  o.polygon = std::size_t(poly - obj->polygonFirst.begin());
  o.triangleInPolygon = std::uint32_t(triangle - *poly);
  return o;
}

std::optional<std::uint64_t> TriangleOrigins::firstTriangle(std::size_t object, std::size_t polygon) const {
  if (object >= objects_.size() || objects_[object].sphere || polygon >= objects_[object].polygonFirst.size())
    return std::nullopt;
  return objects_[object].polygonFirst[polygon];
}

}  // namespace zbuf
