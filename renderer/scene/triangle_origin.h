// Stage: scene. A scene and its tessellation in; for a scene triangle index (contract
// section 5), the object and polygon it came from out, so that a tool can say "pixel (x, y)
// is triangle 812, object 'floor', polygon 40". It follows triangulate.h's order: a polygon
// of k >= 3 vertices gives k - 2 triangles, one of fewer gives none, a sphere gives
// 2 slices (stacks - 1).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "renderer/scene/scene.h"
#include "renderer/scene/triangulate.h"

namespace zbuf {

struct TriangleOrigin {
  std::size_t object = 0;
  std::optional<std::string> objectName;
  bool sphere = false;
  std::size_t polygon = 0;            // within the object (0 for a sphere)
  std::uint32_t triangleInPolygon = 0;  // within the polygon (or the sphere)
};

class TriangleOrigins {
 public:
  TriangleOrigins() = default;
  TriangleOrigins(const Scene& scene, const TessellationOptions& options);

  // nullopt for an index past the scene's last triangle.
  std::optional<TriangleOrigin> find(std::uint32_t triangle) const;
  std::uint64_t triangles() const { return total_; }
  // The scene index of the first triangle of polygon `polygon` of poly set object `object`
  // (the index its next triangle would take when it has none); nullopt for a sphere or an
  // index the scene does not have.
  std::optional<std::uint64_t> firstTriangle(std::size_t object, std::size_t polygon) const;

 private:
  struct ObjectRange {
    std::uint64_t first = 0;  // the object's first triangle index
    std::optional<std::string> name;
    bool sphere = false;
    std::vector<std::uint32_t> polygonFirst;  // per polygon, its first triangle index (polysets)
  };
  std::vector<ObjectRange> objects_;
  std::uint64_t total_ = 0;
};

}  // namespace zbuf
