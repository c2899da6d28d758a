// Stage: scene. The triangles the pipeline draws: three float32 world-space vertices per
// kept triangle, each with its scene-wide triangle index (contract section 5) and the
// diffuse colour of its material. Degenerate triangles were dropped on the way in and are
// counted here (contract section 4, step 1).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/math/camera.h"

namespace zbuf {

struct TriangleSoup {
  std::vector<glm::vec3> positions;         // 3 per triangle, world space
  std::vector<std::uint32_t> index;         // scene triangle index, one per triangle
  std::vector<std::uint32_t> materialRgb;   // 0xRRGGBB diffuse colour, one per triangle
  std::uint64_t input = 0;                  // every triangle of the scene, dropped ones too
  std::uint64_t degenerate3d = 0;           // zero area or a non-finite coordinate
  std::uint64_t degeneratePolygons = 0;     // polygons of fewer than 3 vertices (no index)
  Bounds3 bounds;                           // of every finite vertex of the scene
  std::optional<glm::vec3> lightDirection;  // the scene's first directional light (the way it shines)
  // Per vertex, three per triangle, or empty when the scene has none: each vertex's material
  // colour where an object binds materials per vertex (the others' vertices take their
  // triangle's), and each vertex's unit normal where an object gives normals per vertex or is a
  // sphere (the others' take their triangle's face normal). Smooth shading reads them
  // (triangle_colors.h vertexColors).
  std::vector<std::uint32_t> vertexRgb;
  std::vector<glm::vec3> vertexNormals;
  // Where corners share a position (a closed mesh's vertex is a corner of about six
  // triangles): sharedPositions holds each distinct position once, and corner k is
  // sharedPositions[sharedCorners[k]], bit for bit. Empty, or as long as positions. The
  // renderer then transforms each position once per pass, not once per corner (W2, a sphere:
  // 30,000 corners, 5,100 positions). Whoever changes positions calls shareCorners() again
  // or unshareCorners(); hasSharedCorners() checks only the sizes.
  std::vector<glm::vec3> sharedPositions;
  std::vector<std::uint32_t> sharedCorners;

  std::size_t size() const { return index.size(); }
  bool hasSharedCorners() const { return !positions.empty() && sharedCorners.size() == positions.size(); }
  // Fills sharedPositions and sharedCorners where at most `mostDistinct` of the corners have
  // distinct positions (else leaves them empty: a soup of separate triangles, such as
  // random:, gains nothing and is given up after its first kShareProbeCorners corners; 1
  // shares any soup, for tests). Positions are equal when their bits are: -0 and +0 stay
  // apart, as the transform's results may keep the sign.
  void shareCorners(double mostDistinct = kMostSharedFraction);
  void unshareCorners();
  static constexpr double kMostSharedFraction = 0.5;
  static constexpr std::size_t kShareProbeCorners = 3 * 4096;

  // Appends the scene triangle with the next index, or counts it as degenerate_3d.
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t rgb);
  // The same with isDegenerate3d(a, b, c) known already.
  void add(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t rgb, bool degenerate);
};

// Contract section 4, step 1: zero area (|cross| at or below 1e-12 of the longest edge
// squared, in double) or a coordinate that is not finite.
bool isDegenerate3d(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

}  // namespace zbuf
