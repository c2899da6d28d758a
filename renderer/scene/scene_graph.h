// Stage: scene. A transformation hierarchy in, the flat scene model out: nodes with a name,
// a local transform (translation, rotation, scale), children, and geometry (Composer
// objects: poly sets and spheres, in the node's own frame). flatten() composes the
// transforms root to leaf and bakes them into the objects once per change; the renderer's
// per-redraw work never sees the hierarchy. Composer files load as a flat hierarchy (one
// node per object); glTF 2.0 keeps it (scene/gltf_hierarchy.h). Depends on math only.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "renderer/scene/scene.h"

namespace zbuf {

// The local transform, composed as glTF's: local = T * R * S, so a point is scaled, then
// rotated, then translated; a node's world transform is its parent's world times its local.
// rotation stays a unit quaternion (normalize() after every change that could drift).
struct NodeTransform {
  glm::dvec3 translation{0, 0, 0};
  glm::dquat rotation{1, 0, 0, 0};  // w, x, y, z
  glm::dvec3 scale{1, 1, 1};

  glm::dmat4 matrix() const;
  bool operator==(const NodeTransform&) const = default;
};

struct SceneNode {
  std::string name;
  NodeTransform transform;
  int parent = -1;  // -1 for the root (node 0) only
  std::vector<Object> geometry;
  bool operator==(const SceneNode&) const = default;
};

// Nodes in depth-first pre-order: a node comes after its parent, and its children are the
// nodes that name it as parent, in their order here. nodes[0] is the root.
struct SceneGraph {
  std::vector<SceneNode> nodes;
  std::vector<Light> lights;
  std::optional<Camera> camera;

  std::vector<int> children(int node) const;
  glm::dmat4 worldFromNode(int node) const;
  // Throws std::invalid_argument when the order above does not hold.
  void validate() const;
  bool operator==(const SceneGraph&) const = default;
};

// The flat scene: every node's objects in node order, positions (and sphere frames) in
// world space. objectNode[i] is the node of scene object i, so a triangle's object
// (scene/triangle_origin.h) names its node. A node whose world transform mirrors
// (negative determinant) has its polygons' vertex order reversed, so front faces stay
// front faces (as glTF specifies).
struct FlatScene {
  Scene scene;
  std::vector<int> objectNode;
};
FlatScene flatten(const SceneGraph& graph);

// How flatten() places a node's objects: its world transform, composed from the root down
// (worldFromNode multiplies the other way round, which may differ in the last bit); whether it
// mirrors; whether it is exactly the identity (the objects are then copied bit for bit, -0
// kept, where the product would make it +0). One per node.
struct NodePlacement {
  glm::dmat4 worldFromNode{1.0};
  bool mirrored = false, identity = true;
};
std::vector<NodePlacement> nodePlacements(const SceneGraph& graph);
// A vertex of a node that is not the identity, as flatten() places it.
glm::vec3 flattenedPosition(const glm::dmat4& worldFromNode, const glm::vec3& pNode);
// The index in flatten()'s copy of a poly set of its vertex `vertex`, which is in polygon
// `polygon`: the same, or reversed within the polygon where the node mirrors.
std::uint32_t flattenedVertex(const PolySet& ps, std::size_t polygon, std::uint32_t vertex, bool mirrored);

// A scene as a flat hierarchy: a root named "scene" holding one child per object (named
// after it, or "object N"), identity transforms; lights and camera kept.
SceneGraph graphFromScene(const Scene& scene);

// Bytes for a pipe (the sandboxed importer sends its graph this way) and back. Throws
// std::runtime_error on malformed bytes.
std::string serializeSceneGraph(const SceneGraph& graph);
SceneGraph parseSceneGraph(std::string_view bytes, const std::string& name);

}  // namespace zbuf
