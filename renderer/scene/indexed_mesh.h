// Stage: scene. The shape the procedural primitives are built as: shared vertices and
// index triples, so that a test can walk every edge (closedness, orientation) before the
// mesh is expanded into the triangles a PolySet holds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/scene/scene.h"

namespace zbuf {

struct IndexedMesh {
  std::vector<glm::vec3> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle, front faces counter-clockwise

  std::size_t triangleCount() const { return indices.size() / 3; }
  std::uint32_t addVertex(const glm::vec3& p) {
    vertices.push_back(p);
    return std::uint32_t(vertices.size() - 1);
  }
  void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) { indices.insert(indices.end(), {a, b, c}); }
};

// How closed a mesh is, from its directed edges: a closed, consistently wound mesh has every
// edge (a, b) once and its reverse (b, a) once.
struct EdgeReport {
  std::uint64_t edges = 0;        // undirected
  std::uint64_t boundary = 0;     // used by one triangle only
  std::uint64_t misoriented = 0;  // two triangles run it the same way
  std::uint64_t overShared = 0;   // used by more than two triangles
  bool closedAndOriented() const { return boundary == 0 && misoriented == 0 && overShared == 0; }
};
EdgeReport checkEdges(const IndexedMesh& mesh);

// The mesh as a triangle mesh PolySet (three positions per triangle, in index order) with
// one material, named `name`.
Object meshObject(std::string name, const IndexedMesh& mesh, const Material& material = {});

}  // namespace zbuf
