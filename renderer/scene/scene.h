// Stage: scene. The scene model, shaped after Composer's scene_io (version 2.1): an optional
// camera, lights, and objects (spheres and polygon sets) with their materials. Readers fill
// it (Composer files, Assimp meshes, built-in generators); triangulate.h turns it into the
// triangles the pipeline draws. Depends on math only.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "renderer/math/camera.h"

namespace zbuf {

struct Material {
  glm::vec3 diffColor{0.8f, 0.8f, 0.8f};
  glm::vec3 ambColor{0.2f, 0.2f, 0.2f};
  glm::vec3 specColor{0, 0, 0};
  glm::vec3 emisColor{0, 0, 0};
  float shininess = 0;
  float ktran = 0;

  bool operator==(const Material&) const = default;
};

enum class LightType { Point = 0, Directional = 1, Spot = 2 };

struct Light {
  LightType type = LightType::Point;
  glm::vec3 position{0, 0, 0};
  glm::vec3 direction{0, 0, -1};
  glm::vec3 color{1, 1, 1};
  float dropOffRate = 0;
  float cutOffAngle = 0;

  bool operator==(const Light&) const = default;
};

// An ellipsoid: the unit sphere scaled by radius * xlength (and so on) along its own axes.
struct Sphere {
  glm::vec3 origin{0, 0, 0};
  float radius = 1;
  glm::vec3 xaxis{1, 0, 0};
  float xlength = 1;
  glm::vec3 yaxis{0, 1, 0};
  float ylength = 1;
  glm::vec3 zaxis{0, 0, 1};
  float zlength = 1;

  bool operator==(const Sphere&) const = default;
};

enum class PolySetType { TriMesh = 0, FaceSet = 1, QuadMesh = 2 };
enum class NormalType { PerVertex = 0, PerFace = 1 };
enum class MaterialBinding { PerObject = 0, PerVertex = 1 };

// Polygons stored flat: polygon p owns vertices [polygonStart[p], polygonStart[p + 1]).
// normals, materialIndices and texCoords are empty unless the flags say they are present.
struct PolySet {
  PolySetType type = PolySetType::FaceSet;
  NormalType normType = NormalType::PerFace;
  MaterialBinding materialBinding = MaterialBinding::PerObject;
  bool hasTextureCoords = false;
  std::int64_t rowSize = 0;
  std::vector<std::uint32_t> polygonStart{0};
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<std::int64_t> materialIndices;
  std::vector<glm::vec2> texCoords;

  std::size_t polygonCount() const { return polygonStart.size() - 1; }
  bool operator==(const PolySet&) const = default;
};

struct Object {
  std::optional<std::string> name;
  std::vector<Material> materials;
  std::variant<Sphere, PolySet> shape;

  // Material `index` (a per-vertex index, or 0): one out of range is material 0, and an object
  // without materials has the default one (contract section 5).
  Material material(std::int64_t index) const {
    if (materials.empty()) return Material{};
    return index >= 0 && std::size_t(index) < materials.size() ? materials[std::size_t(index)] : materials[0];
  }

  bool operator==(const Object&) const = default;
};

struct Scene {
  std::optional<Camera> camera;
  std::vector<Light> lights;
  std::vector<Object> objects;

  bool operator==(const Scene&) const = default;
};

}  // namespace zbuf
