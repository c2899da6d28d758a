// Stage: scene. Scene model in, TriangleSoup out: the triangle order that fixes every
// triangle's index and so its colour (contract section 5). The order, documented in
// docs/triangle-order.md:
//  - objects in file order, polygons in order;
//  - a convex polygon of k vertices: the fan (v0, vj, vj+1), j = 1 .. k-2 (quads too);
//  - a non-convex polygon: ear clipping (see earClip below), still k-2 triangles;
//  - a polygon of fewer than 3 vertices: no triangle, counted in degeneratePolygons;
//  - a sphere: a latitude-longitude grid of `slices` x `stacks`, see tessellateSphere.
#pragma once

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/scene/limits.h"
#include "renderer/scene/scene.h"
#include "renderer/scene/triangle_soup.h"

namespace zbuf {

struct TessellationOptions {
  int sphereSlices = 32;  // around the sphere's z axis
  int sphereStacks = 16;  // from the +z pole to the -z pole
  std::uint64_t maxTriangles = kDefaultMaxTriangles;
};

// Thrown before any triangle is made when the scene would make more than maxTriangles.
struct TriangleBudgetError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The number of triangles triangulate() will make, counted without making them (overflow-safe:
// saturates at UINT64_MAX).
std::uint64_t triangleCount(const Scene& scene, const TessellationOptions& options = {});

// Throws TriangleBudgetError ("the scene makes N triangles, more than the budget ...; its
// spheres make M at SxT: a smaller --sphere-res ...") when triangleCount exceeds the budget.
TriangleSoup triangulate(const Scene& scene, const TessellationOptions& options = {});

// The triangles of one sphere at slices x stacks (at least 3 x 2): 2 slices (stacks - 1).
std::uint64_t sphereTriangleCount(int slices, int stacks);

// Triangles of one polygon as index triples into `polygon`, in the documented order:
// the fan when the polygon is convex, ear clipping otherwise. Always k-2 triangles for
// k >= 3 vertices.
std::vector<std::uint32_t> triangulatePolygon(std::span<const glm::vec3> polygon);

// The sphere's triangles, three vertices each, outward faces counter-clockwise: stack by
// stack from the +z pole, within a stack slice by slice in increasing longitude; a cap
// stack gives one triangle per slice, an inner stack two (a, b, c) and (a, c, d) for the
// quad a = (i, j), b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1).
std::vector<glm::vec3> tessellateSphere(const Sphere& sphere, int slices, int stacks);

// One scene triangle of a polygon as triangulate() makes it: its corners, its colour and,
// where the object binds them per vertex, its vertices' colours and normals (a zero normal
// from the file already replaced by the face's). A front end that moves vertices re-makes a
// polygon's triangles with this and patches the soup (session/edited_scene.h), so both agree
// bit for bit.
struct PolygonTriangle {
  glm::vec3 corners[3];
  std::uint32_t rgb = 0;
  bool degenerate = false;  // isDegenerate3d: the soup drops it
  bool hasVertexRgb = false, hasVertexNormals = false;
  std::uint32_t vertexRgb[3] = {};
  glm::vec3 vertexNormals[3] = {};
};
// The k - 2 triangles of polygon `polygon` (of k >= 3 vertices) of the object's poly set, in
// the documented order; none for a shorter polygon.
void polygonTriangles(const Object& object, std::size_t polygon, std::vector<PolygonTriangle>& out);
// A kept triangle's unit face normal, (b - a) x (c - a) in double: the normal a vertex takes
// in the soup's per-vertex normals where its object gives none.
glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// 0xRRGGBB of a material's diffuse colour, each channel round(255 * clamp(c, 0, 1)).
std::uint32_t packRgb(const glm::vec3& colour);

}  // namespace zbuf
